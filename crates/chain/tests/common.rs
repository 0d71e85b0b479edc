//! Shared test helpers: the six reference arms and the Pinocchio CSV reader.

use std::collections::HashMap;
use std::path::PathBuf;

use fuzzymap_chain::{ChainSpec, UrdfChain};

/// The folder of the copied reference data.
pub(crate) fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../chain/tests/data") // also right when fuzzymap-manipulator's tests include this file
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
pub(crate) const PANDA: Case = Case {
    name: "panda",
    urdf: "panda.urdf",
    tool: "panda_hand",
    locked: &["panda_finger_joint1", "panda_finger_joint2"],
    csv: "panda_dynamics.csv",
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

impl Case {
    /// The spec: the tool, the locked joints at 0, gravity (0, 0, −9.81) m/s².
    pub(crate) fn spec(&self) -> ChainSpec {
        self.locked
            .iter()
            .fold(ChainSpec::new(self.tool), |s, j| s.lock(j, 0.0))
    }
    /// The chain in scalar R.
    pub(crate) fn chain<R: fuzzymap_real::Real, const N: usize>(&self) -> UrdfChain<R, N> {
        UrdfChain::from_file(&data(self.urdf), &self.spec()).expect("reference URDF reads")
    }
    /// The CSV rows, as name → value maps.
    pub(crate) fn rows(&self) -> Vec<HashMap<String, f64>> {
        rows_of(self.csv)
    }
}

/// The rows of a reference CSV in tests/data (`#` lines are provenance), as name → value maps.
pub(crate) fn rows_of(file: &str) -> Vec<HashMap<String, f64>> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(data(file))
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

/// `prefix0..prefix{N-1}` of a row.
pub(crate) fn vector<const N: usize>(row: &HashMap<String, f64>, prefix: &str) -> [f64; N] {
    core::array::from_fn(|i| row[&format!("{prefix}{i}")])
}
