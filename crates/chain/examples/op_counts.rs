//! Counted operations of RNEA, CRBA and FK + J per call for each reference arm (the
//! `Counted` scalar: additions + multiplications, divisions, sqrt, sin/cos), on the first
//! state of its Pinocchio vectors. Run: `cargo run -p fuzzymap-chain --example op_counts`.

#[allow(dead_code, unreachable_pub)]
#[path = "../tests/common.rs"]
mod common;

use common::{vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};
use fuzzymap_real::{Counted, OpCounts, Real};

fn count(f: impl FnOnce()) -> OpCounts {
    OpCounts::reset();
    f();
    OpCounts::read()
}

fn show(what: &str, c: OpCounts) -> String {
    format!(
        "{what} {} flops {} div {} trig",
        c.flops(),
        c.divisions,
        c.transcendentals
    )
}

fn arm<const N: usize>(case: &Case) {
    let chain = case.chain::<Counted, N>().chain;
    let row = &case.rows()[0];
    let cnt = |p: &str| vector::<N>(row, p).map(Counted::from_f64);
    let (q, v, a) = (cnt("q"), cnt("v"), cnt("a"));
    let rnea = count(|| {
        core::hint::black_box(chain.inverse_dynamics(&q, &v, &a));
    });
    let crba = count(|| {
        core::hint::black_box(chain.mass_matrix(&q));
    });
    let fkj = count(|| {
        core::hint::black_box(chain.forward_kinematics_and_jacobian(&q));
    });
    let tau = a;
    let fd = count(|| {
        core::hint::black_box(chain.forward_dynamics(&q, &v, &tau).ok());
    });
    println!(
        "{:<11} n={N}: {} | {} | {} | {}",
        case.name,
        show("rnea", rnea),
        show("crba", crba),
        show("fk+J", fkj),
        show("fd", fd)
    );
}

fn main() {
    arm::<3>(&PLANAR3);
    arm::<6>(&UR5);
    arm::<3>(&UR5_ARM3);
    arm::<7>(&PANDA);
    arm::<6>(&SO100);
    arm::<3>(&SO100_ARM3);
}
