//! The n-joint maps of the planar 3-link arm, plain (q1, q2, q3) and structured (q2, q3):
//! errors, counted costs and §4 margins side by side.
//!
//! `cargo run --release -p fuzzymap-mapping --example nd_planar3`

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_mapping::nd::{
    train_nd_maps, ChainModel, JointBox, MapInput, NdBudget, NdMapConfig, NdTask,
};
use fuzzymap_mapping::{MfType, OutputType};

const URDF: &str = include_str!("../../chain/tests/data/planar3.urdf");

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let chain = UrdfChain::<f64, 3>::from_str_named(URDF, "planar3.urdf", &ChainSpec::new("tool"))?;
    let model = ChainModel::new(chain.chain, NdTask::Planar)?;
    let domain = JointBox {
        ranges: vec![[-0.5, 0.5], [0.6, 1.8], [0.3, 1.5]],
        points: vec![7, 9, 9],
    };
    let base = NdMapConfig {
        inputs: vec![MapInput::Joint(0), MapInput::Joint(1), MapInput::Joint(2)],
        mfs: vec![3, 3, 3],
        mf_type: MfType::Gbellmf,
        output_type: OutputType::Linear,
        epochs: 50,
        step_size: 0.01,
        structured: false,
        gravity: false,
        prune: true,
        joint_sums: false,
        domain,
        budget: NdBudget::default(),
    };
    let structured = NdMapConfig {
        inputs: vec![MapInput::Joint(1), MapInput::Joint(2)],
        mfs: vec![3, 3],
        structured: true,
        ..base.clone()
    };
    for (label, config) in [
        ("plain (q1, q2, q3)", base),
        ("structured (q2, q3)", structured),
    ] {
        let t = train_nd_maps(&model, &config, &[], &())?;
        println!("## planar3, {label}\n\n{}", t.table());
    }
    Ok(())
}
