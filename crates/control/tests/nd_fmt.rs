//! PD+FMT for n joints (`nd::PdFmt`) with the maps `fuzzymap_mapping::nd` trains for the planar
//! 3-link arm (`crates/chain/tests/data/planar3.urdf`): the controller's mapped terms are the
//! mapping crate's bit for bit, its operation count is the one the mapping crate reports, its
//! torque stays within the maps' stated errors of PD+MBT with the exact terms, a step
//! allocates nothing; the UR5's mapped g (a `GravityMap`) is within its stated error.

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_control::nd::{MappedGravity, PdFmt};
use fuzzymap_control::{Controller, Gains, JointState, NoFirePolicy, TaskReference};
use fuzzymap_manipulator::{Manipulator, TaskChain, TaskKind};
use fuzzymap_mapping::nd::{
    nd_costs, train_nd_maps, ChainModel, JointBox, MapInput, NdBudget, NdMapConfig, NdMatrix,
    NdModel, NdTask, NdTrainedMaps,
};
use fuzzymap_mapping::{MfType, OutputType};
use fuzzymap_real::{Counted, OpCounts};

const PLANAR3: &str = include_str!("../../chain/tests/data/planar3.urdf");

fn chain() -> fuzzymap_chain::Chain<f64, 3> {
    UrdfChain::<f64, 3>::from_str_named(PLANAR3, "planar3.urdf", &ChainSpec::new("tool"))
        .expect("planar3 reads")
        .chain
}

fn trained(structured: bool) -> (ChainModel<3>, NdTrainedMaps) {
    let model = ChainModel::new(chain(), NdTask::Planar).expect("square task");
    let inputs: Vec<MapInput> = if structured {
        vec![MapInput::Joint(1), MapInput::Joint(2)]
    } else {
        (0..3).map(MapInput::Joint).collect()
    };
    let config = NdMapConfig {
        mfs: vec![2; inputs.len()],
        inputs,
        mf_type: MfType::Trimf,
        output_type: OutputType::Linear,
        epochs: 5,
        step_size: 0.01,
        structured,
        gravity: false,
        prune: true,
        joint_sums: false,
        domain: JointBox {
            ranges: vec![[-0.5, 0.5], [0.6, 1.8], [0.3, 1.5]],
            points: vec![4, 6, 6],
        },
        budget: NdBudget::default(),
    };
    let t = train_nd_maps(&model, &config, &[], &()).expect("trains");
    (model, t)
}

/// States inside the domain (cell centres of a coarse grid).
fn states() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for q1 in [-0.3, 0.1, 0.4] {
        for q2 in [0.8, 1.2, 1.6] {
            for q3 in [0.5, 1.0, 1.3] {
                v.push([q1, q2, q3]);
            }
        }
    }
    v
}

#[test]
fn controller_maps_equal_the_mapping_crates_bit_for_bit_and_cost_what_it_reports() {
    for structured in [false, true] {
        let (model, t) = trained(structured);
        let maps = t.maps.to_fmt_maps::<f64, 3>().unwrap();
        let counted = t.maps.to_fmt_maps::<Counted, 3>().unwrap();
        for q in states() {
            let e = model.exact(&q).unwrap();
            let p = [e.p[0], e.p[1], e.p[2]];
            let ours = maps.mapped(&q, &p, NoFirePolicy::Midpoint).unwrap();
            let theirs = t.maps.mapped(&q, &e.p).unwrap();
            let flat: Vec<u64> = ours
                .jt
                .iter()
                .chain(&ours.bjinv)
                .flatten()
                .map(|v| v.to_bits())
                .collect();
            let expected: Vec<u64> = theirs
                .jt
                .iter()
                .chain(&theirs.bjinv)
                .map(|v| v.to_bits())
                .collect();
            assert_eq!(flat, expected, "structured {structured} at {q:?}");
            OpCounts::reset();
            counted
                .mapped(&q.map(Counted), &p.map(Counted), NoFirePolicy::Midpoint)
                .unwrap();
            let c = OpCounts::read();
            let (_, step) = nd_costs(&t.maps, core::slice::from_ref(&e)).unwrap();
            assert_eq!(c.additions + c.multiplications, step.flops);
            assert_eq!(
                (c.divisions, c.transcendentals),
                (step.divisions, step.transcendentals)
            );
        }
    }
}

#[test]
fn torque_is_pd_mbt_within_the_stated_map_errors() {
    let (model, t) = trained(true);
    let arm = TaskChain::<f64, 3, 3>::new(chain(), TaskKind::Planar).unwrap();
    let gains = Gains {
        kp: 100.0,
        kd: 200.0,
    };
    let mut law = PdFmt::new(arm.clone(), gains, t.maps.to_fmt_maps::<f64, 3>().unwrap()).unwrap();
    let err = |m: NdMatrix, i: usize, k: usize| {
        t.errors
            .iter()
            .find(|(e, _)| e.matrix == m && e.row == i && e.col == k)
            .map_or(f64::NAN, |(_, s)| s.max_abs_error)
    };
    for q in states() {
        let state = JointState {
            q,
            qd: [0.2, -0.1, 0.3],
        };
        let posture = arm.posture(&q);
        let p = arm.task_position(&posture);
        let reference = TaskReference {
            p: [p[0] + 0.003, p[1] - 0.002, p[2] + 0.01],
            v: [0.1, 0.05, -0.2],
            a: [0.5, -1.0, 2.0],
        };
        let tau = law.torque(0.0, &state, &reference).unwrap();
        // PD+MBT (Eq. 10) with the exact terms, from the mapping crate's exact model.
        let e = model.exact(&q).unwrap();
        let pd: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|k| e.jt[(k, i)] * state.qd[k]).sum())
            .collect();
        let pe: Vec<f64> = (0..3).map(|i| reference.p[i] - p[i]).collect();
        let ve: Vec<f64> = (0..3).map(|i| reference.v[i] - pd[i]).collect();
        let u: Vec<f64> = (0..3)
            .map(|i| gains.kd * (ve[i] + gains.kp * pe[i]))
            .collect();
        let a: Vec<f64> = (0..3).map(|i| reference.a[i] + gains.kp * ve[i]).collect();
        for (i, tau_i) in tau.iter().enumerate() {
            let exact: f64 = (0..3)
                .map(|k| e.jt[(i, k)] * u[k] + e.bjinv[(i, k)] * a[k])
                .sum();
            let bound: f64 = (0..3)
                .map(|k| {
                    err(NdMatrix::Jt, i, k) * u[k].abs() + err(NdMatrix::BJinv, i, k) * a[k].abs()
                })
                .sum();
            assert!(
                (tau_i - exact).abs() <= bound * (1.0 + 1e-9) + 1e-9,
                "joint {i} at {q:?}: {tau_i} vs {exact} (bound {bound})"
            );
        }
    }
}

#[test]
fn one_step_allocates_nothing_and_a_state_outside_the_maps_is_an_error() {
    let (_, t) = trained(true);
    let arm = TaskChain::<f64, 3, 3>::new(chain(), TaskKind::Planar).unwrap();
    let mut law = PdFmt::new(
        arm,
        Gains {
            kp: 100.0,
            kd: 200.0,
        },
        t.maps.to_fmt_maps::<f64, 3>().unwrap(),
    )
    .unwrap();
    let state = JointState {
        q: [0.1, 1.2, 1.0],
        qd: [0.0; 3],
    };
    let reference = TaskReference {
        p: [0.4, 0.3, 2.0],
        v: [0.0; 3],
        a: [0.0; 3],
    };
    let before = crate::alloc_free::bytes();
    let tau = law.torque(0.0, &state, &reference).unwrap();
    assert_eq!(crate::alloc_free::bytes(), before);
    assert!(tau.iter().all(|t| t.is_finite()));
    // q3 far outside the trained range: the trimf maps fire no rule (NoFirePolicy::Error).
    let outside = JointState {
        q: [0.1, 1.2, 3.0],
        qd: [0.0; 3],
    };
    assert!(law.torque(0.0, &outside, &reference).is_err());
    // A set without g maps has no gravity map.
    assert!(t.maps.to_gravity_map::<f64, 3>().unwrap().is_none());
}

#[test]
fn mapped_gravity_of_the_ur5_is_within_its_stated_error_and_adds_to_the_torque() {
    use fuzzymap_control::nd::GravityMap;
    let spec = ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
        .iter()
        .fold(ChainSpec::new("tool0"), |s, j| s.lock(j, 0.0));
    let urdf = include_str!("../../chain/tests/data/ur5_robot.urdf");
    let chain = UrdfChain::<f64, 3>::from_str_named(urdf, "ur5_robot.urdf", &spec)
        .unwrap()
        .chain;
    let arm = TaskChain::<f64, 3, 3>::new(chain, TaskKind::Position).unwrap();
    let config = NdMapConfig {
        inputs: vec![MapInput::Joint(1), MapInput::Joint(2)],
        mfs: vec![3, 3],
        mf_type: MfType::Trimf,
        output_type: OutputType::Linear,
        epochs: 5,
        step_size: 0.01,
        structured: true,
        gravity: true,
        prune: true,
        joint_sums: false,
        domain: JointBox {
            ranges: vec![[-0.5, 0.5], [-1.9, -0.9], [0.6, 1.8]],
            points: vec![3, 7, 7],
        },
        budget: NdBudget::default(),
    };
    let t = train_nd_maps(&arm, &config, &[], &()).unwrap();
    let mut g_map = t
        .maps
        .to_gravity_map::<f64, 3>()
        .unwrap()
        .expect("g is mapped");
    let gains = Gains {
        kp: 100.0,
        kd: 200.0,
    };
    let maps = || t.maps.to_fmt_maps::<f64, 3>().unwrap();
    let mut with_g =
        PdFmt::with_gravity(arm.clone(), gains, maps(), MappedGravity(g_map.clone())).unwrap();
    let mut without = PdFmt::new(arm.clone(), gains, maps()).unwrap();
    for q in [[-0.2, -1.5, 1.0], [0.3, -1.1, 1.5], [0.0, -1.7, 0.8]] {
        let posture = arm.posture(&q);
        let p = arm.task_position(&posture);
        let g = g_map.gravity_torque(&q, &p).unwrap();
        let exact = NdModel::exact(&arm, &q).unwrap().g;
        for (i, (gi, ei)) in g.iter().zip(exact.iter()).enumerate() {
            let stated = t
                .errors
                .iter()
                .find(|(e, _)| e.matrix == NdMatrix::Gravity && e.row == i)
                .unwrap()
                .1;
            // Off the checking grid: allow twice the stated maximum (+ rounding).
            assert!(
                (gi - ei).abs() <= 2.0 * stated.max_abs_error + 1e-9,
                "g_{} at {q:?}: {gi} vs {ei}",
                i + 1
            );
        }
        let state = JointState {
            q,
            qd: [0.1, 0.0, -0.1],
        };
        let reference = TaskReference {
            p,
            v: [0.0; 3],
            a: [0.0; 3],
        };
        let (a, b) = (
            with_g.torque(0.0, &state, &reference).unwrap(),
            without.torque(0.0, &state, &reference).unwrap(),
        );
        for i in 0..3 {
            assert_eq!((b[i] + g[i]).to_bits(), a[i].to_bits());
        }
    }
}
