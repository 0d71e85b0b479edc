//! The plant's RK4 stages specialised for speed (issue 12, item 5): the same model (Eq. 1, 4,
//! 5, 7) as [`Arm::forward_dynamics`], evaluated with fewer and shorter-latency operations.
//!
//! Two changes, each a rounding-level difference from [`Arm::forward_dynamics`]:
//!
//! * **One `sin_cos` per RK4 step, or per control period.** B and C depend on q2 only. The
//!   stages sit at q2 + δ, δ a few h·q̇2 from the step's start (|δ| ≤ dt |q̇2| ≤ 5·10⁻³ rad for
//!   dt = 10⁻⁴ s and 50 rad/s), or from the control period's first step in
//!   `Plant::rk4_steps` (which takes a new pivot once |δ| at a step's start exceeds half of
//!   [`TAYLOR_MAX_DELTA`]), so from
//!   (sin q2, cos q2) of a nearby [`Pivot`] each stage's pair is the Taylor polynomial of
//!   degree 6 of sin and cos about q2 (the angle-addition formulas with the series of sin δ
//!   and cos δ, multiplied out), evaluated by Estrin's scheme. Beyond [`TAYLOR_MAX_DELTA`]
//!   the stage falls back to `sin_cos` of its angle.
//! * **No division on the velocity chain.** det B depends on the stage angle only, so
//!   1/det B is computed as soon as the angle is known, in parallel with the previous stage,
//!   and q̈ = (adj B · r) · (1/det B) multiplies, with adj B distributed over the terms of r
//!   so that the chain from q̇ to q̈ is short ([`StageInertia::acceleration`]).

use fuzzymap_arm::{Arm, Vec2};
use fuzzymap_real::Real;

/// |δ| (rad) up to which [`Pivot::sin_cos_at`] uses the Taylor polynomials: 2⁻⁷ ≈ 7.8·10⁻³.
///
/// Truncation bound (Lagrange remainder; every derivative of sin and cos is at most 1 in
/// magnitude): |sin(q2 + δ) − P₆(δ)| ≤ |δ|⁷/7! ≤ 2⁻⁴⁹/5040 < 2⁻⁶¹, the same for cos: below
/// 1/256 of an ulp of 1 (2⁻⁵³), far below the rounding of the evaluation itself (≤ 1 ulp).
pub(crate) const TAYLOR_MAX_DELTA: f64 = 1.0 / 128.0;

/// An angle q2 with its `sin_cos` and the Taylor coefficients of sin and cos about it, from
/// which RK4 stages nearby (q2 + δ, |δ| ≤ [`TAYLOR_MAX_DELTA`]) take their sine and cosine.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pivot {
    /// q2, rad.
    q2: f64,
    /// sin q2, cos q2.
    sin_cos: (f64, f64),
    /// sin⁽ᵏ⁾(q2)/k!, k = 0 … 6.
    sin_series: [f64; 7],
    /// cos⁽ᵏ⁾(q2)/k!, k = 0 … 6.
    cos_series: [f64; 7],
}

impl Pivot {
    /// The pivot at q2 (rad): one `sin_cos`.
    #[inline(always)]
    pub(crate) fn at(q2: f64) -> Self {
        let (s, c) = Real::sin_cos(q2);
        // d/dq: sin → cos → −sin → −cos → sin; divided by k!.
        let f = [
            1.0,
            1.0,
            0.5,
            1.0 / 6.0,
            1.0 / 24.0,
            1.0 / 120.0,
            1.0 / 720.0,
        ];
        let sin_d = [s, c, -s, -c, s, c, -s];
        let cos_d = [c, -s, -c, s, c, -s, -c];
        Pivot {
            q2,
            sin_cos: (s, c),
            sin_series: core::array::from_fn(|k| sin_d[k] * f[k]),
            cos_series: core::array::from_fn(|k| cos_d[k] * f[k]),
        }
    }

    /// (sin(q2 + δ), cos(q2 + δ)): the pivot's own pair for δ = +0 exactly, the Taylor
    /// polynomials for |δ| ≤ [`TAYLOR_MAX_DELTA`], else `sin_cos` of fl(q2 + δ) (also for a
    /// NaN δ: the NaN propagates). δ enters unrounded: the pair is that of the exact q2 + δ,
    /// where [`Arm::forward_dynamics`] sees the rounded fl(q2 + δ) (≤ ½ ulp of q2 apart).
    #[inline(always)]
    pub(crate) fn sin_cos_at(&self, delta: f64) -> (f64, f64) {
        if delta.to_bits() == 0 {
            self.sin_cos
        } else if delta.abs() <= TAYLOR_MAX_DELTA {
            let d2 = delta * delta;
            let d4 = d2 * d2;
            (
                taylor6(&self.sin_series, delta, d2, d4),
                taylor6(&self.cos_series, delta, d2, d4),
            )
        } else {
            Real::sin_cos(self.q2 + delta)
        }
    }
}

/// a₀ + a₁δ + … + a₆δ⁶ by Estrin's scheme (depth 5 instead of Horner's 12), the small terms
/// summed first and a₀ added last (one rounding at the value's magnitude).
#[inline(always)]
fn taylor6(a: &[f64; 7], d: f64, d2: f64, d4: f64) -> f64 {
    let t1 = a[2] + a[3] * d;
    let t2 = (a[4] + a[5] * d) + a[6] * d2;
    a[0] + ((a[1] * d + d2 * t1) + d4 * t2)
}

/// The terms of the forward dynamics that depend on the stage angle only: adj B (Eq. 4),
/// adj B · h sin q2 (Eq. 5) and 1/det B.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StageInertia {
    /// adj B = [[b22, −b12], [−b21, b11]], kg m².
    adj: [[f64; 2]; 2],
    /// adj B · h sin q2, (kg m²)².
    adj_h_sin: [[f64; 2]; 2],
    /// 1 / det B, 1/(kg m²)².
    inv_det: f64,
}

impl StageInertia {
    /// adj B, adj B · h sin q2 and 1/det B from (sin q2, cos q2).
    #[inline]
    pub(crate) fn new(arm: &Arm<f64>, (sin_q2, cos_q2): (f64, f64)) -> Self {
        let b = arm.mass_matrix_from_cos(cos_q2);
        let m = &b.0;
        let adj = [[m[1][1], -m[0][1]], [-m[1][0], m[0][0]]];
        let hs = arm.h() * sin_q2;
        StageInertia {
            adj,
            adj_h_sin: adj.map(|row| row.map(|a| a * hs)),
            inv_det: 1.0 / b.det(),
        }
    }

    /// q̈ = B⁻¹ (τ − C q̇ − F q̇), rad/s² (Eq. 1 with g = 0), the model of
    /// [`Arm::forward_dynamics`] with C q̇ of Eq. 5 written out,
    ///
    /// τ − C q̇ − F q̇ = (τ1 − μ1 q̇1 + h s2 q̇2 (2 q̇1 + q̇2), τ2 − μ2 q̇2 − h s2 q̇1²),
    ///
    /// and adj B distributed over the terms, so that the terms linear and quadratic in q̇ are
    /// summed last and 1/det B multiplies the sum:
    /// q̈_j = ((adj_j1 (τ1 − μ1 q̇1) + adj_j2 (τ2 − μ2 q̇2)) + ((adj_j1 h s2 q̇2)(2 q̇1 + q̇2) −
    /// (adj_j2 h s2 q̇1) q̇1)) / det B. Performance (issue 12): from q̇ to q̈ the chain is
    /// five operations deep instead of ten; the rounding differs from
    /// [`Arm::forward_dynamics`]' by a few ε of the terms' scale (|adj B| |r| / det B). No
    /// finiteness check: NaN and ∞ propagate; the caller checks once per RK4 step.
    #[inline]
    pub(crate) fn acceleration(&self, arm: &Arm<f64>, qd: Vec2<f64>, tau: Vec2<f64>) -> Vec2<f64> {
        let p = arm.params();
        let (v0, v1) = (qd[0], qd[1]);
        let r = [tau[0] - p.mu1 * v0, tau[1] - p.mu2 * v1];
        let w = 2.0 * v0 + v1;
        let row = |j: usize| {
            let (a, ah) = (&self.adj[j], &self.adj_h_sin[j]);
            let linear = a[0] * r[0] + a[1] * r[1];
            let quadratic = (ah[0] * v1) * w - (ah[1] * v0) * v0;
            (linear + quadratic) * self.inv_det
        };
        [row(0), row(1)]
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

    #[test]
    fn beyond_the_bound_and_at_zero_the_stage_uses_sin_cos_bit_for_bit() {
        let q2 = 1.352261;
        let pivot = Pivot::at(q2);
        let a = q2 + 2.0 * TAYLOR_MAX_DELTA;
        let got = pivot.sin_cos_at(a - q2);
        let want = Real::sin_cos(a);
        assert_eq!(
            (got.0.to_bits(), got.1.to_bits()),
            (want.0.to_bits(), want.1.to_bits())
        );
        let got = pivot.sin_cos_at(0.0);
        let want = Real::sin_cos(q2);
        assert_eq!(
            (got.0.to_bits(), got.1.to_bits()),
            (want.0.to_bits(), want.1.to_bits())
        );
        assert!(pivot.sin_cos_at(f64::NAN).0.is_nan());
    }

    proptest! {
        #[test]
        fn stage_sin_cos_matches_libm(
            q2 in prop_oneof![
                -4.0 * core::f64::consts::PI..4.0 * core::f64::consts::PI,
                -1e-2..1e-2_f64,
            ],
            v in -50.0..50.0_f64,
            h in prop::sample::select(vec![0.5e-4, 1e-4, 2e-4, 1e-3]),
        ) {
            let a = q2 + h * v;
            let (s, c) = Pivot::at(q2).sin_cos_at(h * v);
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
            // With libm's pair: the same B and h sin q2; the terms are summed in another order
            // and multiplied by 1/det B, so the error is bounded by the terms' scale
            // (|adj B| |r| / det B), not by |q̈| (cancellation).
            let exact = StageInertia::new(&arm, Real::sin_cos(q2)).acceleration(&arm, qd, tau);
            // With the Taylor pair: B, C move by ~1 ulp of their entries too.
            let at = StageInertia::new(&arm, Pivot::at(start).sin_cos_at(q2 - start));
            let fast = at.acceleration(&arm, qd, tau);
            let b = arm.mass_matrix([0.0, q2]);
            let det = b.det();
            let r_scale = t0.abs().max(t1.abs()) + 3.0 * arm.h() * 2500.0 + 50.0;
            let scale = (b.at(0, 0) + 2.0 * b.at(0, 1).abs() + b.at(1, 1)) * r_scale / det;
            for j in 0..2 {
                prop_assert!((exact[j] - reference[j]).abs() <= 8.0 * f64::EPSILON * scale,
                    "libm pair {j}: {} vs {}", exact[j], reference[j]);
                prop_assert!((fast[j] - reference[j]).abs() <= 8.0 * f64::EPSILON * scale,
                    "stage {j}: {} vs {}", fast[j], reference[j]);
            }
        }
    }
}
