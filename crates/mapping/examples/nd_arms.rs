//! What the structure of an arm saves: plain maps of (q1, q2, q3) against structured maps of
//! (q2, q3) with the exact rotation by q1, for the planar 3-link arm, the UR5 and the SO-100
//! (wrists locked at 0; g mapped where gravity acts).
//!
//! `cargo run --release -p fuzzymap-mapping --example nd_arms`

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_mapping::nd::{
    train_nd_maps, ChainModel, JointBox, MapInput, NdBudget, NdMapConfig, NdMatrix, NdTask,
    NdTrainedMaps,
};
use fuzzymap_mapping::{MfType, OutputType};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../chain/tests/data/");

struct Case {
    name: &'static str,
    urdf: &'static str,
    tool: &'static str,
    locked: &'static [&'static str],
    task: NdTask,
    ranges: [[f64; 2]; 3],
}

const CASES: [Case; 3] = [
    Case {
        name: "planar3",
        urdf: "planar3.urdf",
        tool: "tool",
        locked: &[],
        task: NdTask::Planar,
        ranges: [[-0.5, 0.5], [0.6, 1.8], [0.3, 1.5]],
    },
    Case {
        name: "ur5_arm3",
        urdf: "ur5_robot.urdf",
        tool: "tool0",
        locked: &["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"],
        task: NdTask::Position,
        ranges: [[-0.5, 0.5], [-1.9, -0.9], [0.6, 1.8]],
    },
    Case {
        name: "so100_arm3",
        urdf: "so100.urdf",
        tool: "jaw",
        locked: &["wrist_flex", "wrist_roll", "gripper"],
        task: NdTask::Position,
        ranges: [[-0.5, 0.5], [0.8, 2.0], [-2.0, -0.8]],
    },
];

/// The largest max/range over the elements of Jᵀ and B J⁻¹ (`gravity` false) or of g.
fn worst_rel(t: &NdTrainedMaps, gravity: bool) -> f64 {
    t.errors
        .iter()
        .filter(|(e, _)| (e.matrix == NdMatrix::Gravity) == gravity)
        .map(|(_, e)| e.max_rel_error)
        .filter(|v| v.is_finite())
        .fold(f64::NAN, f64::max)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("| arm | maps | inputs | maps trained | rules | params | flops/step | div | transc | worst max/range Jᵀ, B J⁻¹ | worst max/range g | margin Ψ2 | margin Ψ1 |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &CASES {
        let spec = c
            .locked
            .iter()
            .fold(ChainSpec::new(c.tool), |s, j| s.lock(j, 0.0));
        let text = std::fs::read_to_string(format!("{DATA}{}", c.urdf))?;
        let chain = UrdfChain::<f64, 3>::from_str_named(&text, c.urdf, &spec)?;
        let model = ChainModel::new(chain.chain, c.task)?;
        let gravity = c.task == NdTask::Position;
        let plain = NdMapConfig {
            inputs: (0..3).map(MapInput::Joint).collect(),
            mfs: vec![3, 3, 3],
            mf_type: MfType::Gbellmf,
            output_type: OutputType::Linear,
            epochs: 50,
            step_size: 0.01,
            structured: false,
            gravity,
            prune: true,
            joint_sums: false,
            domain: JointBox {
                ranges: c.ranges.to_vec(),
                points: vec![7, 9, 9],
            },
            budget: NdBudget::default(),
        };
        let structured = NdMapConfig {
            inputs: vec![MapInput::Joint(1), MapInput::Joint(2)],
            mfs: vec![3, 3],
            structured: true,
            ..plain.clone()
        };
        for (label, config) in [("plain", &plain), ("structured", &structured)] {
            let t = train_nd_maps(&model, config, &[], &())?;
            let s = &t.step_cost;
            let trained = t.elements.iter().filter(|e| e.cost.rules > 0).count();
            let inputs: Vec<String> = config
                .inputs
                .iter()
                .map(|&i| fuzzymap_mapping::nd::input_name(i, c.task))
                .collect();
            println!(
                "| {} | {label}{} | {} | {trained} of {} | {} | {} | {} | {} | {} | {:.2e} | {:.2e} | {:.4} | {:.4} |",
                c.name,
                if gravity { " + g" } else { "" },
                inputs.join(", "),
                t.elements.len(),
                s.rules,
                s.params,
                s.flops,
                s.divisions,
                s.transcendentals,
                worst_rel(&t, false),
                worst_rel(&t, true),
                t.margins[0].min_eig,
                t.margins[1].min_eig,
            );
            if std::env::var_os("ND_TABLES").is_some() {
                eprintln!("{} {label}\n{}", c.name, t.table());
            }
            if let Some(r) = t.factorisation_residual {
                eprintln!("{} {label}: factorisation residual {r:.1e}", c.name);
            }
            if let Some(r) = t.gravity_q1_residual {
                eprintln!("{} {label}: g(q) - g(0, q2, q3) relative {r:.1e}", c.name);
            }
        }
    }
    Ok(())
}
