//! The ticks of a periodic clock, exact in units of its base clock's interval: a base clock
//! `Clock(T)` is start 0 and interval 1 (times `T`); `subSample`, `superSample`,
//! `shiftSample` and `backSample` (spec 16.5.2) scale and shift them by rational factors,
//! so sub-clocks of one base tick at exactly the instants the spec gives.
//!
//! Plain data and arithmetic; reads and changes nothing else.

/// A positive or zero rational number `num / den`, `den > 0`, in lowest terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Rat {
    pub num: i64,
    pub den: i64,
}

fn gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1) as i64
}

impl Rat {
    pub const ZERO: Rat = Rat { num: 0, den: 1 };
    pub const ONE: Rat = Rat { num: 1, den: 1 };

    /// `num / den`, `None` when `den` is zero or the result overflows.
    pub fn new(num: i64, den: i64) -> Option<Rat> {
        if den == 0 {
            return None;
        }
        let sign: i64 = if den < 0 { -1 } else { 1 };
        let g = gcd(num, den);
        Some(Rat {
            num: sign.checked_mul(num / g)?,
            den: sign.checked_mul(den / g)?,
        })
    }

    pub fn mul(self, o: Rat) -> Option<Rat> {
        Rat::new(self.num.checked_mul(o.num)?, self.den.checked_mul(o.den)?)
    }

    pub fn div(self, o: Rat) -> Option<Rat> {
        Rat::new(self.num.checked_mul(o.den)?, self.den.checked_mul(o.num)?)
    }

    pub fn add(self, o: Rat) -> Option<Rat> {
        let num = (self.num.checked_mul(o.den)?).checked_add(o.num.checked_mul(self.den)?)?;
        Rat::new(num, self.den.checked_mul(o.den)?)
    }

    pub fn sub(self, o: Rat) -> Option<Rat> {
        self.add(Rat::new(-o.num, o.den)?)
    }

    /// The largest rational of which both are whole multiples.
    pub fn gcd(self, o: Rat) -> Option<Rat> {
        if self.num == 0 {
            return Some(o);
        }
        if o.num == 0 {
            return Some(self);
        }
        let num = gcd(self.num.checked_mul(o.den)?, o.num.checked_mul(self.den)?);
        Rat::new(num, self.den.checked_mul(o.den)?)
    }
}

/// The instants `(start + k * interval) * T` of a clock whose base interval is `T`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Ticks {
    pub start: Rat,
    pub interval: Rat,
}

/// How a clock operator relates the clock of its result to the clock of its argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Derive {
    /// `subSample(u, n)`: every n-th tick.
    Sub(i64),
    /// `superSample(u, n)`: n ticks per tick.
    Super(i64),
    /// `shiftSample(u, k, r)`: shifted later by k/r intervals.
    Shift(Rat),
    /// `backSample(u, k, r)`: shifted earlier by k/r intervals.
    Back(Rat),
}

impl Ticks {
    pub const BASE: Ticks = Ticks {
        start: Rat::ZERO,
        interval: Rat::ONE,
    };

    /// The ticks of the result of `derive` applied to an argument on these ticks.
    pub fn derived(self, derive: Derive) -> Option<Ticks> {
        let Ticks { start, interval } = self;
        Some(match derive {
            Derive::Sub(n) => Ticks {
                start,
                interval: interval.mul(Rat::new(n, 1)?)?,
            },
            Derive::Super(n) => Ticks {
                start,
                interval: interval.div(Rat::new(n, 1)?)?,
            },
            Derive::Shift(by) => Ticks {
                start: start.add(interval.mul(by)?)?,
                interval,
            },
            Derive::Back(by) => Ticks {
                start: start.sub(interval.mul(by)?)?,
                interval,
            },
        })
    }

    /// The ticks of the argument whose result under `derive` ticks here.
    pub fn source(self, derive: Derive) -> Option<Ticks> {
        let inverse = match derive {
            Derive::Sub(n) => Derive::Super(n),
            Derive::Super(n) => Derive::Sub(n),
            Derive::Shift(by) => Derive::Back(by),
            Derive::Back(by) => Derive::Shift(by),
        };
        self.derived(inverse)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rat {
        Rat::new(n, d).unwrap()
    }

    #[test]
    fn sub_clocks_of_a_base_clock_tick_on_its_rational_grid() {
        let fast = Ticks::BASE.derived(Derive::Super(3)).unwrap();
        assert_eq!(fast.interval, r(1, 3));
        let shifted = fast.derived(Derive::Shift(r(1, 2))).unwrap();
        assert_eq!(shifted.start, r(1, 6));
        assert_eq!(shifted.source(Derive::Shift(r(1, 2))), Some(fast));
        assert_eq!(r(1, 3).gcd(r(1, 2)), Some(r(1, 6)));
        assert_eq!(r(2, 4), r(1, 2));
        assert_eq!(Rat::new(1, 0), None);
    }
}
