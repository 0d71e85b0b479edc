//! Shared test helpers: the reference arms of fuzzymap-chain's conformance data (read from
//! `crates/chain/tests/data`, Pinocchio 4.1 vectors; provenance in its README.md).

use std::collections::HashMap;
use std::path::PathBuf;

use fuzzymap_chain::{Chain, ChainSpec, UrdfChain};

/// The chain crate's folder of copied reference data.
fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../chain/tests/data")
        .join(file)
}

/// One reference arm: URDF, tool link, locked joints, CSV.
pub(crate) struct Case {
    pub(crate) name: &'static str,
    pub(crate) urdf: &'static str,
    pub(crate) tool: &'static str,
    pub(crate) locked: &'static [&'static str],
    pub(crate) csv: &'static str,
}

pub(crate) const PLANAR3: Case = Case {
    name: "planar3",
    urdf: "planar3.urdf",
    tool: "tool",
    locked: &[],
    csv: "planar3_dynamics.csv",
};
pub(crate) const UR5: Case = Case {
    name: "ur5",
    urdf: "ur5_robot.urdf",
    tool: "tool0",
    locked: &[],
    csv: "ur5_dynamics.csv",
};
pub(crate) const UR5_ARM3: Case = Case {
    name: "ur5_arm3",
    urdf: "ur5_robot.urdf",
    tool: "tool0",
    locked: &["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"],
    csv: "ur5_arm3_dynamics.csv",
};
pub(crate) const SO100: Case = Case {
    name: "so100",
    urdf: "so100.urdf",
    tool: "jaw",
    locked: &[],
    csv: "so100_dynamics.csv",
};
pub(crate) const SO100_ARM3: Case = Case {
    name: "so100_arm3",
    urdf: "so100.urdf",
    tool: "jaw",
    locked: &["wrist_flex", "wrist_roll", "gripper"],
    csv: "so100_arm3_dynamics.csv",
};
pub(crate) const PANDA: Case = Case {
    name: "panda",
    urdf: "panda.urdf",
    tool: "panda_hand",
    locked: &["panda_finger_joint1", "panda_finger_joint2"],
    csv: "panda_dynamics.csv",
};

impl Case {
    /// The chain: the tool, the locked joints at 0, gravity (0, 0, −9.81) m/s².
    pub(crate) fn chain<const N: usize>(&self) -> Chain<f64, N> {
        let spec = self
            .locked
            .iter()
            .fold(ChainSpec::new(self.tool), |s, j| s.lock(j, 0.0));
        UrdfChain::from_file(&data(self.urdf), &spec)
            .expect("reference URDF reads")
            .chain
    }
    /// The CSV rows, as name → value maps.
    pub(crate) fn rows(&self) -> Vec<HashMap<String, f64>> {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .from_path(data(self.csv))
            .expect("reference CSV opens");
        let headers = reader.headers().expect("header").clone();
        reader
            .records()
            .map(|r| {
                let r = r.expect("record");
                headers
                    .iter()
                    .zip(r.iter())
                    .map(|(h, v)| (h.to_string(), v.parse().expect("number")))
                    .collect()
            })
            .collect()
    }
}

/// `prefix0..prefix{N-1}` of a row.
pub(crate) fn vector<const N: usize>(row: &HashMap<String, f64>, prefix: &str) -> [f64; N] {
    core::array::from_fn(|i| row[&format!("{prefix}{i}")])
}

/// Largest |ours − reference| / max(1, ‖reference‖∞).
pub(crate) fn rel_error(ours: &[f64], reference: &[f64]) -> f64 {
    let scale = reference.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    ours.iter()
        .zip(reference)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}
