#![doc = include_str!("../README.md")]
#![no_std]

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
mod counted;
pub mod f32math;
mod num;

pub use num::Num;

#[cfg(feature = "std")]
pub use counted::{Counted, OpCounts};

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real scalar: what fuzzymap's model, inference engine and controllers compute with.
///
/// Implemented for `f64`, `f32` and (feature `std`) the operation-counting [`Counted`].
/// Transcendental functions on `f64` come from `libm`; on `f32` from [`f32math`], which
/// never touches f64 (see its table and the crate README for the measured errors). Both are
/// the same functions with and without `std`.
pub trait Real:
    Copy
    + Debug
    + Display
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// Converts from `f64` (rounding to nearest for `f32`).
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64` (exact for `f32` and `f64`).
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine (argument in radians).
    fn sin(self) -> Self;
    /// Cosine (argument in radians).
    fn cos(self) -> Self;
    /// Four-quadrant arctangent of `self / x`, in radians.
    fn atan2(self, x: Self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// self^e for a real exponent.
    fn powf(self, e: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// True unless NaN or ±∞.
    fn is_finite(self) -> bool;
    /// `Some(k)` when the value is exactly the integer k, 0 ≤ k ≤ `u32::MAX` (−0 gives 0),
    /// else `None`. For f32 computed in f32 and integers only.
    fn to_u32_exact(self) -> Option<u32>;
    /// The smaller of two values (the other one when one is NaN).
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
    /// The larger of two values.
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self {
            other
        } else {
            self
        }
    }
    /// Sine and cosine together.
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
}

macro_rules! impl_real {
    ($t:ty, $sqrt:path, $sin:path, $cos:path, $sincos:path, $atan2:path, $exp:path, $ln:path, $pow:path, $abs:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            #[inline]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                // IEEE 754 square root is correctly rounded, so the inlined hardware
                // instruction of `std` and `libm`'s function give the same bits.
                #[cfg(feature = "std")]
                {
                    <$t>::sqrt(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    $sqrt(self)
                }
            }
            #[inline]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $cos(self)
            }
            /// libm's `sincos`: the argument reduction and the kernels of `sin` and `cos`
            /// (FreeBSD msun), done once, so the same bits as `(sin, cos)` for half the
            /// reduction (the plant's RK4 stages call it 800,000 times per 20 s run).
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                $sincos(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $atan2(self, x)
            }
            #[inline]
            fn exp(self) -> Self {
                $exp(self)
            }
            #[inline]
            fn ln(self) -> Self {
                $ln(self)
            }
            #[inline]
            fn powf(self, e: Self) -> Self {
                $pow(self, e)
            }
            #[inline]
            fn abs(self) -> Self {
                $abs(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            #[allow(clippy::float_cmp)] // an exact integer test is the point
            fn to_u32_exact(self) -> Option<u32> {
                let k = self as u32; // saturating; NaN gives 0
                (k as $t == self).then_some(k)
            }
        }
    };
}

impl_real!(
    f64,
    libm::sqrt,
    libm::sin,
    libm::cos,
    libm::sincos,
    libm::atan2,
    libm::exp,
    libm::log,
    libm::pow,
    libm::fabs
);
/// `f32`: everything from [`f32math`], single precision throughout.
impl Real for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline]
    fn from_f64(v: f64) -> Self {
        v as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        f32math::sqrt(self)
    }
    #[inline]
    fn sin(self) -> Self {
        f32math::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        f32math::cos(self)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        f32math::sin_cos(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        f32math::atan2(self, x)
    }
    #[inline]
    fn exp(self) -> Self {
        f32math::exp(self)
    }
    #[inline]
    fn ln(self) -> Self {
        f32math::ln(self)
    }
    #[inline]
    fn powf(self, e: Self) -> Self {
        f32math::powf(self, e)
    }
    #[inline]
    fn abs(self) -> Self {
        f32math::fabs(self)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline]
    #[allow(clippy::float_cmp)] // an exact integer test is the point
    fn to_u32_exact(self) -> Option<u32> {
        let k = self as u32; // saturating (2³² gives u32::MAX, hence the bound); NaN gives 0
        (self < 4_294_967_296.0 && k as f32 == self).then_some(k)
    }
}

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn f64_functions_match_std() {
        let x = 0.7_f64;
        assert!((Real::sin(x) - x.sin()).abs() < 1e-16);
        assert!((Real::atan2(x, -0.3) - x.atan2(-0.3)).abs() < 1e-15);
        assert!((Real::powf(x, 2.5) - x.powf(2.5)).abs() < 1e-15);
        assert!((Real::min(1.0_f64, 2.0) - 1.0).abs() < 1e-300);
        assert_eq!(Real::sqrt(2.0_f64).to_bits(), libm::sqrt(2.0).to_bits());
        assert_eq!(Real::sqrt(2.0_f32).to_bits(), libm::sqrtf(2.0).to_bits());
    }

    #[test]
    fn to_u32_exact_accepts_only_integers() {
        for (x, want) in [
            (2.0, Some(2)),
            (-0.0, Some(0)),
            (16.0, Some(16)),
            (2.5, None),
            (-1.0, None),
        ] {
            assert_eq!(Real::to_u32_exact(x as f32), want, "{x}");
            assert_eq!(Real::to_u32_exact(x), want, "{x}");
        }
        assert_eq!(Real::to_u32_exact(f32::NAN), None);
        assert_eq!(Real::to_u32_exact(4_294_967_296.0_f32), None);
        assert_eq!(Real::to_u32_exact(4_294_967_296.0_f64), None);
        assert_eq!(Real::to_u32_exact(f64::INFINITY), None);
    }
}
