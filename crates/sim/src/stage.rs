//! The plant's RK4 stages specialised for speed (issue 12, item 5): the same model (Eq. 1, 4,
//! 5, 7) as [`Arm::forward_dynamics`], evaluated with fewer and shorter-latency operations.
//!
//! Two changes, each a rounding-level difference from [`Arm::forward_dynamics`]:
//!
//! * **One `sin_cos` per RK4 step.** B and C depend on q2 only. The stages of one step sit at
//!   q2 + δ with δ = h·v, |δ| ≤ dt·|q̇2| (≤ 5·10⁻³ rad for dt = 10⁻⁴ s and 50 rad/s), so from
//!   (sin q2, cos q2) at the step's start the angle-addition formulas
//!   sin(q2 + δ) = sin q2 + (cos q2 · sin δ − sin q2 · (1 − cos δ)) and
//!   cos(q2 + δ) = cos q2 − (sin q2 · sin δ + cos q2 · (1 − cos δ)) give each stage's pair, with
//!   sin δ and 1 − cos δ from short Taylor polynomials ([`small_sin_versin`]). Beyond
//!   [`TAYLOR_MAX_DELTA`] the stage falls back to `sin_cos` of its angle.
//! * **No division on the velocity chain.** det B depends on the stage angle only, so
//!   1/det B is computed as soon as the angle is known, in parallel with the previous stage,
//!   and q̈ = (adj B · r) · (1/det B) multiplies.

use fuzzymap_arm::{Arm, Mat2, Vec2};
use fuzzymap_real::Real;

/// |δ| (rad) up to which [`small_sin_versin`] is used: 2⁻⁷ ≈ 7.8·10⁻³ rad.
///
/// Truncation bounds (Lagrange remainders of alternating series with decreasing terms), for
/// |δ| ≤ 2⁻⁷: sin δ = δ − δ³/6 + δ⁵/120 + r₁ with |r₁| ≤ δ⁷/5040, relative to |sin δ| ≥
/// |δ|(1 − δ²/6): ≤ 1.0001 · δ⁶/5040 ≤ 4.6·10⁻¹⁷ < 2⁻⁵⁴; 1 − cos δ = δ²/2 − δ⁴/24 + δ⁶/720 + r₂
/// with |r₂| ≤ δ⁸/40320, relative to 1 − cos δ ≥ (δ²/2)(1 − δ²/12): ≤ 1.0001 · δ⁶/20160 ≤
/// 1.2·10⁻¹⁷ < 2⁻⁵⁶. Both are below half an ulp of the value (2⁻⁵³ relative), and the terms
/// they enter are at most |δ| ≤ 2⁻⁷ times the result, so the truncation is ≤ 2⁻⁶¹ of the stage's
/// sine or cosine.
pub(crate) const TAYLOR_MAX_DELTA: f64 = 1.0 / 128.0;

/// (sin δ, 1 − cos δ) for |δ| ≤ [`TAYLOR_MAX_DELTA`], Taylor polynomials of degree 5 and 6
/// (truncation below 2⁻⁵⁴ relative, see [`TAYLOR_MAX_DELTA`]).
#[inline]
pub(crate) fn small_sin_versin(delta: f64) -> (f64, f64) {
    let d2 = delta * delta;
    let sin = delta + delta * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0));
    let versin = d2 * (0.5 + d2 * (-1.0 / 24.0 + d2 * (1.0 / 720.0)));
    (sin, versin)
}

/// (sin(q2 + δ), cos(q2 + δ)) of a stage from (sin q2, cos q2) = `start` by angle addition,
/// or `sin_cos` of fl(q2 + δ) when |δ| exceeds [`TAYLOR_MAX_DELTA`] (or is NaN: the NaN then
/// propagates either way). δ enters unrounded: the pair is that of the exact q2 + δ, where
/// [`Arm::forward_dynamics`] sees the rounded fl(q2 + δ) (≤ ½ ulp of q2 apart).
#[inline]
pub(crate) fn stage_sin_cos(start_q2: f64, start: (f64, f64), delta: f64) -> (f64, f64) {
    if delta.abs() <= TAYLOR_MAX_DELTA {
        let (s0, c0) = start;
        let (sd, vd) = small_sin_versin(delta);
        (s0 + (c0 * sd - s0 * vd), c0 - (s0 * sd + c0 * vd))
    } else {
        Real::sin_cos(start_q2 + delta)
    }
}

/// The terms of the forward dynamics that depend on the stage angle only: B (Eq. 4), 1/det B
/// and h sin q2 (Eq. 5).
#[derive(Debug, Clone, Copy)]
pub(crate) struct StageInertia {
    /// B, kg m².
    b: Mat2<f64>,
    /// 1 / det B, 1/(kg m²)².
    inv_det: f64,
    /// h sin q2, kg m².
    h_sin: f64,
}

impl StageInertia {
    /// B, 1/det B and h sin q2 from (sin q2, cos q2).
    #[inline]
    pub(crate) fn new(arm: &Arm<f64>, (sin_q2, cos_q2): (f64, f64)) -> Self {
        let b = arm.mass_matrix_from_cos(cos_q2);
        StageInertia {
            b,
            inv_det: 1.0 / b.det(),
            h_sin: arm.h() * sin_q2,
        }
    }

    /// q̈ = B⁻¹ (τ − C q̇ − F q̇), rad/s² (Eq. 1 with g = 0): the expressions of
    /// [`Arm::forward_dynamics`] (C from Eq. 5 as `Arm::coriolis`) with the division by det B
    /// replaced by the product with 1/det B (≤ 1 ulp more rounding). No finiteness check: NaN
    /// and ∞ propagate; the caller checks once per RK4 step.
    #[inline]
    pub(crate) fn acceleration(&self, arm: &Arm<f64>, qd: Vec2<f64>, tau: Vec2<f64>) -> Vec2<f64> {
        let hs = self.h_sin;
        let c = Mat2::new(-hs * qd[1], -hs * (qd[0] + qd[1]), hs * qd[0], 0.0);
        let cqd = c.mul_vec(qd);
        let p = arm.params();
        let rhs = [
            tau[0] - cqd[0] - p.mu1 * qd[0],
            tau[1] - cqd[1] - p.mu2 * qd[1],
        ];
        let m = &self.b.0;
        [
            (m[1][1] * rhs[0] - m[0][1] * rhs[1]) * self.inv_det,
            (m[0][0] * rhs[1] - m[1][0] * rhs[0]) * self.inv_det,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fuzzymap_arm::ArmParams;
    use proptest::prelude::*;

    fn arm() -> Arm<f64> {
        Arm::new(ArmParams::table1()).unwrap()
    }

    /// |a − b| in units of the last place of the larger magnitude (0 when equal).
    fn ulps(a: f64, b: f64) -> f64 {
        let scale = a.abs().max(b.abs());
        if scale == 0.0 {
            return 0.0;
        }
        (a - b).abs() / (f64::EPSILON * 2f64.powi(scale.log2().floor() as i32))
    }

    #[test]
    fn taylor_polynomials_match_libm_up_to_the_bound() {
        for i in 0..=2000 {
            let d = TAYLOR_MAX_DELTA * (i as f64 / 1000.0 - 1.0);
            let (s, v) = small_sin_versin(d);
            assert!(ulps(s, d.sin()) <= 1.0, "sin {d}: {s} vs {}", d.sin());
            // 1 − cos δ from libm loses the low bits of cos δ ≈ 1; compare with 2 sin²(δ/2).
            let exact_v = 2.0 * (d / 2.0).sin().powi(2);
            assert!(ulps(v, exact_v) <= 2.0, "versin {d}: {v} vs {exact_v}");
        }
    }

    #[test]
    fn beyond_the_bound_the_stage_uses_sin_cos_bit_for_bit() {
        let q2 = 1.352261;
        let a = q2 + 2.0 * TAYLOR_MAX_DELTA;
        let got = stage_sin_cos(q2, Real::sin_cos(q2), a - q2);
        let want = Real::sin_cos(a);
        assert_eq!(got.0.to_bits(), want.0.to_bits());
        assert_eq!(got.1.to_bits(), want.1.to_bits());
    }

    proptest! {
        #[test]
        fn stage_sin_cos_matches_libm(
            q2 in prop_oneof![
                -4.0 * core::f64::consts::PI..4.0 * core::f64::consts::PI,
                -1e-2..1e-2_f64,
            ],
            v in -50.0..50.0_f64,
            h in prop::sample::select(vec![0.5e-4, 1e-4, 1e-3]),
        ) {
            let a = q2 + h * v;
            let (s, c) = stage_sin_cos(q2, Real::sin_cos(q2), h * v);
            // The reference at the exact q2 + hv: libm at the rounded a, moved by the rounding
            // error e = (q2 − a) + hv (exact, Fast2Sum, |q2| ≥ |hv| here) to first order.
            let (sa, ca) = Real::sin_cos(a);
            let e = (q2 - a) + h * v;
            if (h * v).abs() > TAYLOR_MAX_DELTA {
                // The fallback: libm at the rounded angle, bit for bit.
                prop_assert_eq!((s.to_bits(), c.to_bits()), (sa.to_bits(), ca.to_bits()));
                return Ok(());
            }
            let (ls, lc) = (sa + ca * e, ca - sa * e);
            // Absolute: a few units of 2⁻⁵³ (libm's own error is < 1 ulp).
            prop_assert!((s - ls).abs() <= 2.0 * f64::EPSILON, "sin {a}: {s} vs {ls}");
            prop_assert!((c - lc).abs() <= 2.0 * f64::EPSILON, "cos {a}: {c} vs {lc}");
        }

        #[test]
        fn stage_acceleration_matches_forward_dynamics(
            q2 in -4.0 * core::f64::consts::PI..4.0 * core::f64::consts::PI,
            v0 in -50.0..50.0_f64,
            v1 in -50.0..50.0_f64,
            t0 in -50.0..50.0_f64,
            t1 in -50.0..50.0_f64,
            h in -1e-4..1e-4_f64,
        ) {
            let arm = arm();
            // The stage's angle from a step that started 0 … 10⁻⁴ rad·s⁻¹·v away.
            let start = q2 - h * v1;
            let (qd, tau) = ([v0, v1], [t0, t1]);
            let reference = arm.forward_dynamics([0.3, q2], qd, tau).unwrap();
            // With libm's pair: only 1/det B instead of ÷ det B differs, ≤ 2 ulp.
            let exact = StageInertia::new(&arm, Real::sin_cos(q2)).acceleration(&arm, qd, tau);
            // With the angle-addition pair: B, C move by ~1 ulp of their entries, so the error
            // is bounded by the entries' scale (|adj B| |r| / det B), not by |q̈| (cancellation).
            let at = StageInertia::new(&arm, stage_sin_cos(start, Real::sin_cos(start), q2 - start));
            let fast = at.acceleration(&arm, qd, tau);
            let b = arm.mass_matrix([0.0, q2]);
            let det = b.det();
            let r_scale = t0.abs().max(t1.abs()) + 3.0 * arm.h() * 2500.0 + 50.0;
            let scale = (b.at(0, 0) + 2.0 * b.at(0, 1).abs() + b.at(1, 1)) * r_scale / det;
            for j in 0..2 {
                prop_assert!(ulps(exact[j], reference[j]) <= 2.0,
                    "1/det {j}: {} vs {}", exact[j], reference[j]);
                prop_assert!((fast[j] - reference[j]).abs() <= 8.0 * f64::EPSILON * scale,
                    "stage {j}: {} vs {}", fast[j], reference[j]);
            }
        }
    }
}
