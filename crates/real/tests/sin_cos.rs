//! `Real::sin_cos` for f64 is libm's `sincos`: the same bits as `sin` and `cos` apart (the
//! plant's RK4 stages rely on it to stay bit-identical, issue 12).

use fuzzymap_real::Real;

fn same(x: f64) {
    let (s, c) = Real::sin_cos(x);
    assert_eq!(s.to_bits(), Real::sin(x).to_bits(), "sin({x:e})");
    assert_eq!(c.to_bits(), Real::cos(x).to_bits(), "cos({x:e})");
}

#[test]
fn f64_sin_cos_has_the_bits_of_sin_and_cos() {
    // Every branch: tiny (|x| < 2^-27 √2 and the window up to 2^-26 where sin returns x),
    // |x| ≤ π/4 without reduction, medium and large reductions, all four quadrants.
    for x in [
        0.0, -0.0, 1e-300, 1e-9, 8e-9, 1.2e-8, 1.4e-8, 0.5, 0.785, 0.786, 1.352261, -0.501598, 3.0,
        1e3, 1e9, 1e300,
    ] {
        same(x);
        same(-x);
    }
    // A dense sweep over the arm's working range and beyond (a fixed LCG, no dependency).
    let mut u: u64 = 0x2545_F491_4F6C_DD1D;
    for _ in 0..200_000 {
        u = u
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let x = ((u >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 40.0;
        same(x);
        same(f64::from_bits(u >> 2));
    }
    let (s, c) = Real::sin_cos(f64::NAN);
    assert!(s.is_nan() && c.is_nan());
}
