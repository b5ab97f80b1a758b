//! What the native code reads besides its arrays, and the Rust functions it calls for the
//! instructions it does not compile inline (events, delays, user functions, the
//! transcendental functions and the tangent rules of `symbolic::tape_eval`). Every helper
//! computes exactly what the interpreter computes for the same instruction (mostly by
//! calling the same function), so that both backends agree bit for bit. Reads the
//! evaluation context; writes what the interpreter writes (relation states, crossings).

use std::any::Any;
use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::symbolic::{
    Ctx, Fn1, Fn2, Mode, Relation, apply_fn1, apply_fn2, crossing, fn1_tangent, fn2_tangent,
    pow_tangent, relation_holds,
};

/// The per-call environment; the native code loads its first fields at fixed offsets.
#[repr(C)]
pub struct Env {
    pub time: f64,
    pub initial: f64,
    pub terminal: f64,
    /// 1 for a tangent along time, else 0.
    pub time_tangent: f64,
    pub samples: *const bool,
    /// Null: no crossing functions asked for.
    crossings: *mut f64,
    n_crossings: usize,
    /// The `Ctx` of this call, its lifetime erased; valid for the call only.
    ctx: *mut c_void,
    /// A panic inside a helper, resumed once the native code has returned.
    panic: Option<Box<dyn Any + Send>>,
}

impl Env {
    pub fn new(ctx: &mut Ctx, crossings: Option<&mut [f64]>) -> Env {
        let (c, n) = match crossings {
            Some(c) => (c.as_mut_ptr(), c.len()),
            None => (std::ptr::null_mut(), 0),
        };
        Env {
            time: ctx.time,
            initial: b2f(ctx.initial),
            terminal: b2f(ctx.terminal),
            time_tangent: b2f(ctx.delay_slope.is_some()),
            samples: ctx.samples.as_ptr(),
            crossings: c,
            n_crossings: n,
            ctx: ctx as *mut Ctx as *mut c_void,
            panic: None,
        }
    }

    /// Re-raises a panic a helper caught (unwinding through native frames is not possible).
    pub fn finish(self) {
        if let Some(p) = self.panic {
            std::panic::resume_unwind(p);
        }
    }

    /// # Safety
    /// Only while the call that made this environment runs.
    unsafe fn ctx<'a>(&mut self) -> &'a mut Ctx<'a> {
        unsafe { &mut *(self.ctx as *mut Ctx<'a>) }
    }

    /// Runs `f` with the context; a panic is kept for [`Env::finish`] and gives NaN.
    fn guarded(&mut self, f: impl FnOnce(&mut Ctx) -> f64) -> f64 {
        let ctx = unsafe { self.ctx() };
        match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
            Ok(v) => v,
            Err(p) => {
                self.panic.get_or_insert(p);
                f64::NAN
            }
        }
    }
}

fn b2f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

pub const RELATIONS: [Relation; 6] = [
    Relation::Lt,
    Relation::Le,
    Relation::Gt,
    Relation::Ge,
    Relation::Eq,
    Relation::Ne,
];

pub const FN1: [Fn1; 18] = [
    Fn1::Abs,
    Fn1::Sign,
    Fn1::Sqrt,
    Fn1::Sin,
    Fn1::Cos,
    Fn1::Tan,
    Fn1::Asin,
    Fn1::Acos,
    Fn1::Atan,
    Fn1::Sinh,
    Fn1::Cosh,
    Fn1::Tanh,
    Fn1::Exp,
    Fn1::Log,
    Fn1::Log10,
    Fn1::Ceil,
    Fn1::Floor,
    Fn1::Integer,
];

pub const FN2: [Fn2; 6] = [Fn2::Atan2, Fn2::Min, Fn2::Max, Fn2::Div, Fn2::Mod, Fn2::Rem];

/// The index of `x` in `table` (every variant is listed: the tables are complete).
pub fn code_of<T: PartialEq>(table: &[T], x: &T) -> u32 {
    table.iter().position(|t| t == x).unwrap_or(0) as u32
}

/// An event relation, as the interpreter's `Op::Event`.
pub extern "C" fn event(env: *mut Env, k: u32, rel: u32, x: f64, y: f64) -> f64 {
    let env = unsafe { &mut *env };
    let (crossings, n) = (env.crossings, env.n_crossings);
    env.guarded(|ctx| {
        let k = k as usize;
        let rel = RELATIONS[rel as usize];
        if ctx.mode == Mode::Event {
            ctx.relations[k] = relation_holds(rel, x, y);
        }
        if !crossings.is_null() {
            let c = unsafe { std::slice::from_raw_parts_mut(crossings, n) };
            let band = ctx
                .bands
                .get(k)
                .map_or(0.0, |h| h * (x.abs().max(y.abs()) + 1e-3));
            c[k] = crossing(rel, x - y, band, ctx.relations[k]);
        }
        b2f(ctx.relations[k])
    })
}

pub extern "C" fn delay(env: *mut Env, k: u32, x: f64, t: f64) -> f64 {
    let env = unsafe { &mut *env };
    env.guarded(|ctx| (ctx.delay)(k, x, t))
}

pub extern "C" fn call(env: *mut Env, f: u32, args: *const f64, n: u32) -> f64 {
    let env = unsafe { &mut *env };
    let args = unsafe { std::slice::from_raw_parts(args, n as usize) };
    env.guarded(|ctx| (ctx.call)(f, args))
}

pub extern "C" fn fn1(f: u32, x: f64) -> f64 {
    apply_fn1(FN1[f as usize], x)
}

pub extern "C" fn fn2(f: u32, x: f64, y: f64) -> f64 {
    apply_fn2(FN2[f as usize], x, y)
}

pub extern "C" fn pow(x: f64, y: f64) -> f64 {
    x.powf(y)
}

pub extern "C" fn powi(x: f64, n: i32) -> f64 {
    x.powi(n)
}

pub extern "C" fn pow_t(a: f64, b: f64, v: f64, da: f64, db: f64) -> f64 {
    pow_tangent(a, b, v, da, db)
}

pub extern "C" fn powi_t(a: f64, n: i32, da: f64) -> f64 {
    if da != 0.0 {
        n as f64 * a.powi(n - 1) * da
    } else {
        0.0
    }
}

pub extern "C" fn fn1_t(f: u32, x: f64, v: f64, dx: f64) -> f64 {
    if dx != 0.0 {
        fn1_tangent(FN1[f as usize], x, v, dx)
    } else {
        0.0
    }
}

pub extern "C" fn fn2_t(f: u32, a: f64, b: f64, da: f64, db: f64) -> f64 {
    if da != 0.0 || db != 0.0 {
        fn2_tangent(FN2[f as usize], a, b, da, db)
    } else {
        0.0
    }
}

/// A delay's tangent, as the interpreter's.
pub extern "C" fn delay_t(env: *mut Env, k: u32, dx: f64, dt: f64, ddt: f64) -> f64 {
    let env = unsafe { &mut *env };
    env.guarded(|ctx| match ctx.delay_slope.as_mut() {
        Some(slope) => slope(k, dx, dt, ddt),
        None if dt == 0.0 => dx,
        None => 0.0,
    })
}

/// A user function's tangent: the interpreter's central difference, argument by argument.
pub extern "C" fn call_t(
    env: *mut Env,
    f: u32,
    args: *const f64,
    dargs: *const f64,
    n: u32,
) -> f64 {
    let env = unsafe { &mut *env };
    let r = unsafe { std::slice::from_raw_parts(args, n as usize) };
    let d = unsafe { std::slice::from_raw_parts(dargs, n as usize) };
    env.guarded(|ctx| {
        let mut out = 0.0;
        let mut a = r.to_vec();
        for (j, &dj) in d.iter().enumerate() {
            if dj == 0.0 {
                continue;
            }
            let x = r[j];
            let h = 6.0554544523933395e-6 * x.abs().max(1.0);
            a.copy_from_slice(r);
            a[j] = x + h;
            let hi = (ctx.call)(f, &a);
            a[j] = x - h;
            let lo = (ctx.call)(f, &a);
            out += (hi - lo) / (2.0 * h) * dj;
        }
        out
    })
}
