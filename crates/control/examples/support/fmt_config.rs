//! The map settings that the `nd_fmt_load` example and the `nd_fmt` bench share: structured
//! maps of q2 … qN, triangular MFs, 20 epochs, over the joint box around the samples.

use fuzzymap_mapping::nd::{JointBox, MapInput, NdBudget, NdMapConfig};
use fuzzymap_mapping::{MfType, OutputType};

/// `mfs` triangular MFs per input with `output` consequents, g mapped when `gravity`; the box
/// covers `states` with a 0.05 rad margin, 7 points per joint (4 with 2 MFs).
pub(crate) fn fmt_config<const N: usize>(
    states: &[Vec<f64>],
    gravity: bool,
    mfs: usize,
    output: OutputType,
) -> Result<NdMapConfig, fuzzymap_mapping::MappingError> {
    Ok(NdMapConfig {
        inputs: (1..N).map(MapInput::Joint).collect(),
        mfs: vec![mfs; N - 1],
        mf_type: MfType::Trimf,
        output_type: output,
        epochs: 20,
        step_size: 0.01,
        structured: true,
        gravity,
        prune: true,
        joint_sums: false,
        domain: JointBox::covering(states, 0.05, &[if mfs > 2 { 7 } else { 4 }; N])?,
        budget: NdBudget::default(),
    })
}
