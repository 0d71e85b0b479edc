//! The full UR5 (6 joints) with the pose task: plain maps of (q1 … q6) against structured maps
//! of (q2 … q6), 2 trimf per input, constant outputs, g mapped.
//!
//! `cargo run --release -p fuzzymap-mapping --example nd_ur5_pose`

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_manipulator::{TaskChain, TaskKind};
use fuzzymap_mapping::nd::{train_nd_maps, JointBox, MapInput, NdBudget, NdMapConfig, NdMatrix};
use fuzzymap_mapping::{MfType, OutputType};

const URDF: &str = include_str!("../../chain/tests/data/ur5_robot.urdf");

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let chain =
        UrdfChain::<f64, 6>::from_str_named(URDF, "ur5_robot.urdf", &ChainSpec::new("tool0"))?;
    let model = TaskChain::<f64, 6, 6>::new(chain.chain, TaskKind::Pose)?;
    let ranges = vec![
        [-0.3, 0.3],
        [-1.6, -1.2],
        [1.0, 1.4],
        [-1.7, -1.3],
        [1.0, 1.4],
        [-0.2, 0.2],
    ];
    let plain = NdMapConfig {
        inputs: (0..6).map(MapInput::Joint).collect(),
        mfs: vec![2; 6],
        mf_type: MfType::Trimf,
        output_type: OutputType::Constant,
        epochs: 20,
        step_size: 0.01,
        structured: false,
        gravity: true,
        prune: true,
        joint_sums: false,
        domain: JointBox {
            ranges,
            points: vec![4; 6],
        },
        budget: NdBudget::default(),
    };
    let structured = NdMapConfig {
        inputs: (1..6).map(MapInput::Joint).collect(),
        mfs: vec![2; 5],
        structured: true,
        ..plain.clone()
    };
    println!("| maps | maps trained | rules | params | flops | div | transc | cmp | worst max/range Jᵀ, B J⁻¹ | margin Ψ2 | margin Ψ1 |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for (label, config) in [
        ("plain (q1 … q6)", &plain),
        ("structured (q2 … q6)", &structured),
    ] {
        let t = train_nd_maps(&model, config, &[], &())?;
        let s = &t.step_cost;
        let worst = t
            .errors
            .iter()
            .filter(|(e, _)| e.matrix != NdMatrix::Gravity)
            .map(|(_, e)| e.max_rel_error)
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        let trained = t.elements.iter().filter(|e| e.cost.rules > 0).count();
        println!(
            "| {label} | {trained} of {} | {} | {} | {} | {} | {} | {} | {worst:.2e} | {:.4} | {:.4} |",
            t.elements.len(), s.rules, s.params, s.flops, s.divisions, s.transcendentals, s.comparisons, t.margins[0].min_eig, t.margins[1].min_eig
        );
    }
    Ok(())
}
