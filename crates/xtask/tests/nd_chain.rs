//! The chain the n-joint firmware builds from generated literals (`gen/chain_<exp>.rs`) is the
//! host's URDF chain, bit for bit.
//!
//! `tests/data/chain_<exp>.rs` are outputs of `xtask::nd::codegen::chain_to_rust` (written by
//! `cargo run -p xtask -- embedded --out target/embedded` into `target/embedded/gen/`, copied
//! here): the test compiles them, compares the chain they build with the f32 chain read from
//! the experiment's URDF, and checks that the generator still writes exactly those files.

use std::path::{Path, PathBuf};

use fuzzymap_experiment::chain::load_chain;
use fuzzymap_manipulator::TaskChain;
use xtask::nd::codegen::chain_to_rust;

/// The generated chain of `planar3`.
pub mod planar3 {
    include!("data/chain_planar3.rs");
}
/// The generated chain of `ur5_position`.
pub mod ur5_position {
    include!("data/chain_ur5_position.rs");
}
/// The generated chain of `ur5_pose` (6 joints).
pub mod ur5_pose {
    include!("data/chain_ur5_pose.rs");
}
/// The generated chain of `so100_position`.
pub mod so100_position {
    include!("data/chain_so100_position.rs");
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The experiment's URDF chain in f32 with its task, as `xtask::nd::prepare` reads it.
fn urdf_chain<const N: usize>(file: &str) -> TaskChain<f32, N, N> {
    let exp = load_chain(&root().join(file)).unwrap();
    let chain = fuzzymap_chain::UrdfChain::<f32, N>::from_str_named(
        &exp.urdf_text,
        &exp.urdf.display().to_string(),
        &exp.spec,
    )
    .unwrap()
    .chain;
    TaskChain::new(chain, exp.task).unwrap()
}

fn check<const N: usize>(file: &str, generated: Option<TaskChain<f32, N, N>>, text: &str) {
    let host = urdf_chain::<N>(file);
    let target = generated.expect("the generated chain builds");
    assert_eq!(
        target, host,
        "{file}: generated chain differs from the URDF chain"
    );
    for (a, b) in target.chain().links().iter().zip(host.chain().links()) {
        let bits = |m: &[[f32; 3]; 3]| m.map(|r| r.map(f32::to_bits));
        assert_eq!(bits(&a.inertia.rotational), bits(&b.inertia.rotational));
        assert_eq!(
            bits(&a.joint_placement.rotation),
            bits(&b.joint_placement.rotation)
        );
    }
    assert_eq!(
        chain_to_rust(&host, file),
        text,
        "{file}: regenerate the fixture"
    );
}

#[test]
fn planar3_generated_chain_is_the_urdf_chain() {
    check(
        "experiments/planar3.toml",
        planar3::task_chain(),
        include_str!("data/chain_planar3.rs"),
    );
}

#[test]
fn ur5_position_generated_chain_is_the_urdf_chain() {
    check(
        "experiments/ur5-position.toml",
        ur5_position::task_chain(),
        include_str!("data/chain_ur5_position.rs"),
    );
}

#[test]
fn so100_position_generated_chain_is_the_urdf_chain() {
    check(
        "experiments/so100-position.toml",
        so100_position::task_chain(),
        include_str!("data/chain_so100_position.rs"),
    );
}

#[test]
fn ur5_pose_generated_chain_is_the_urdf_chain() {
    check(
        "experiments/ur5-pose.toml",
        ur5_pose::task_chain(),
        include_str!("data/chain_ur5_pose.rs"),
    );
}
