//! Forward-mode dual numbers `a + b eps` (the derivative along one direction), and the
//! arithmetic the hand-written model needs, over plain `f64` too, so one right-hand side
//! gives values and exact Jacobian-vector products.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual(pub f64, pub f64);

pub trait Num:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Mul<f64, Output = Self>
    + From<f64>
{
    fn val(self) -> f64;
    fn sqrt(self) -> Self;
    fn powf(self, e: f64) -> Self;
    fn sq(self) -> Self {
        self * self
    }
    /// `exp(-self)`.
    fn neg_exp(self) -> Self;
}

impl Num for f64 {
    fn val(self) -> f64 {
        self
    }
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    fn powf(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    fn neg_exp(self) -> f64 {
        (-self).exp()
    }
}

impl From<f64> for Dual {
    fn from(v: f64) -> Dual {
        Dual(v, 0.0)
    }
}

impl Add for Dual {
    type Output = Dual;
    fn add(self, o: Dual) -> Dual {
        Dual(self.0 + o.0, self.1 + o.1)
    }
}

impl Sub for Dual {
    type Output = Dual;
    fn sub(self, o: Dual) -> Dual {
        Dual(self.0 - o.0, self.1 - o.1)
    }
}

impl Mul for Dual {
    type Output = Dual;
    fn mul(self, o: Dual) -> Dual {
        Dual(self.0 * o.0, self.1 * o.0 + self.0 * o.1)
    }
}

impl Mul<f64> for Dual {
    type Output = Dual;
    fn mul(self, k: f64) -> Dual {
        Dual(self.0 * k, self.1 * k)
    }
}

impl Div for Dual {
    type Output = Dual;
    fn div(self, o: Dual) -> Dual {
        let q = self.0 / o.0;
        Dual(q, (self.1 - q * o.1) / o.0)
    }
}

impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual(-self.0, -self.1)
    }
}

impl Num for Dual {
    fn val(self) -> f64 {
        self.0
    }
    fn sqrt(self) -> Dual {
        let r = self.0.sqrt();
        Dual(r, self.1 / (2.0 * r))
    }
    fn powf(self, e: f64) -> Dual {
        let p = self.0.powf(e);
        Dual(p, e * self.0.powf(e - 1.0) * self.1)
    }
    fn neg_exp(self) -> Dual {
        let v = (-self.0).exp();
        Dual(v, -v * self.1)
    }
}
