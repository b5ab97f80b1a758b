//! Hand-computed values of the table look-ups.

use super::external::{self, TableError};
use super::time_table::{TimeEvents, TimeOptions};
use super::*;
use crate::eval::{Array, Value};

fn matrix(rows: &[&[f64]]) -> Matrix {
    let cols = rows[0].len();
    Matrix::new(
        rows.len(),
        cols,
        rows.iter().flat_map(|r| r.iter().copied()).collect(),
    )
}

fn close(a: f64, b: f64) {
    assert!((a - b).abs() < 1e-12, "{a} != {b}");
}

fn linear(e: Extrapolation) -> Table1D {
    let m = matrix(&[&[0.0, 0.0, 10.0], &[1.0, 2.0, 20.0], &[3.0, 3.0, 0.0]]);
    Table1D::new(&m, &[2, 3], Smoothness::LinearSegments, e).unwrap()
}

#[test]
fn linear_segments_interpolate_each_column_with_their_slope() {
    let t = linear(Extrapolation::LastTwoPoints);
    close(t.value(1, 0.5).unwrap(), 1.0);
    close(t.value(1, 2.0).unwrap(), 2.5);
    close(t.value(2, 2.0).unwrap(), 10.0);
    close(t.derivative(1, 2.0, 2.0).unwrap(), 1.0);
    close(t.minimum_abscissa(), 0.0);
    close(t.maximum_abscissa(), 3.0);
    assert!(t.value(3, 1.0).unwrap_err().contains("output index 3"));
}

#[test]
fn extrapolation_options_outside_the_range() {
    let two = linear(Extrapolation::LastTwoPoints);
    close(two.value(1, -1.0).unwrap(), -2.0);
    close(two.value(1, 5.0).unwrap(), 4.0);
    close(two.derivative(1, 5.0, 1.0).unwrap(), 0.5);
    let hold = linear(Extrapolation::HoldLastPoint);
    close(hold.value(1, -1.0).unwrap(), 0.0);
    close(hold.value(1, 5.0).unwrap(), 3.0);
    close(hold.derivative(1, 5.0, 1.0).unwrap(), 0.0);
    let periodic = linear(Extrapolation::Periodic);
    close(periodic.value(1, 3.5).unwrap(), 1.0);
    close(periodic.value(1, -2.5).unwrap(), 1.0);
    let none = linear(Extrapolation::NoExtrapolation);
    let e = none.value(1, 5.0).unwrap_err();
    assert!(e.contains("u = 5") && e.contains("[0, 3]"), "{e}");
}

#[test]
fn constant_segments_hold_the_previous_point() {
    let m = matrix(&[&[0.0, 0.0], &[1.0, 2.0], &[3.0, 3.0]]);
    let t = Table1D::new(
        &m,
        &[2],
        Smoothness::ConstantSegments,
        Extrapolation::HoldLastPoint,
    );
    let t = t.unwrap();
    close(t.value(1, 0.5).unwrap(), 0.0);
    close(t.value(1, 1.0).unwrap(), 2.0);
    close(t.value(1, 2.9).unwrap(), 2.0);
    close(t.value(1, 3.0).unwrap(), 3.0);
    close(t.derivative(1, 2.0, 1.0).unwrap(), 0.0);
}

#[test]
fn akima_slopes_by_hand() {
    // Secants 0, 1, 0, 0; Akima's slopes are -0.5, 0.5, 0, 0, 0.
    let m = matrix(&[&[0., 0.], &[1., 0.], &[2., 1.], &[3., 1.], &[4., 1.]]);
    let s = Smoothness::ContinuousDerivative;
    let t = Table1D::new(&m, &[2], s, Extrapolation::LastTwoPoints).unwrap();
    close(t.value(1, 1.5).unwrap(), 0.5625);
    close(t.value(1, 0.5).unwrap(), -0.125);
    close(t.value(1, 3.5).unwrap(), 1.0);
    close(t.derivative(1, 1.0, 1.0).unwrap(), 0.5);
    close(t.derivative(1, 0.0, 1.0).unwrap(), -0.5);
    // Extrapolated with the end slope.
    close(t.value(1, -1.0).unwrap(), 0.5);
}

#[test]
fn akima_reproduces_a_straight_line() {
    let m = matrix(&[&[0., 1.], &[1., 3.], &[2., 5.], &[4., 9.], &[7., 15.]]);
    let s = Smoothness::ContinuousDerivative;
    let t = Table1D::new(&m, &[2], s, Extrapolation::LastTwoPoints).unwrap();
    close(t.value(1, 3.3).unwrap(), 7.6);
    close(t.derivative(1, 5.5, 1.0).unwrap(), 2.0);
    close(t.value(1, 9.0).unwrap(), 19.0);
}

#[test]
fn monotone_splines_by_hand() {
    // Secants 1 and 0.5 over widths 1 and 2.
    let m = matrix(&[&[0., 0.], &[1., 1.], &[3., 2.]]);
    let e = Extrapolation::LastTwoPoints;
    let fb = Table1D::new(&m, &[2], Smoothness::MonotoneContinuousDerivative1, e).unwrap();
    close(fb.derivative(1, 1.0, 1.0).unwrap(), 9.0 / 13.0);
    close(fb.value(1, 2.0).unwrap(), 1.375 + 0.25 * 9.0 / 13.0);
    let st = Table1D::new(&m, &[2], Smoothness::MonotoneContinuousDerivative2, e).unwrap();
    close(st.derivative(1, 1.0, 1.0).unwrap(), 2.5 / 3.0);
    close(st.value(1, 2.0).unwrap(), 1.375 + 0.25 * 2.5 / 3.0);
}

#[test]
fn monotone_splines_stay_monotone_where_akima_overshoots() {
    let m = matrix(&[&[0., 0.], &[1., 0.], &[2., 1.], &[3., 1.], &[4., 1.]]);
    for s in [
        Smoothness::MonotoneContinuousDerivative1,
        Smoothness::MonotoneContinuousDerivative2,
    ] {
        let t = Table1D::new(&m, &[2], s, Extrapolation::HoldLastPoint).unwrap();
        let ys: Vec<f64> = (0..=400)
            .map(|k| t.value(1, k as f64 / 100.0).unwrap())
            .collect();
        assert!(ys.windows(2).all(|w| w[1] >= w[0] - 1e-15), "{s:?}");
    }
}

#[test]
fn bad_tables_are_errors() {
    let m = matrix(&[&[0., 0.], &[0., 1.]]);
    let e = Table1D::new(
        &m,
        &[2],
        Smoothness::LinearSegments,
        Extrapolation::HoldLastPoint,
    );
    assert!(e.unwrap_err().contains("strictly increasing"));
    let m = matrix(&[&[0., 0.], &[1., 1.]]);
    let e = Table1D::new(
        &m,
        &[3],
        Smoothness::LinearSegments,
        Extrapolation::HoldLastPoint,
    );
    assert!(e.unwrap_err().contains("column number 3"));
    let single = matrix(&[&[0., 4.]]);
    let t = Table1D::new(
        &single,
        &[2],
        Smoothness::ContinuousDerivative,
        Extrapolation::NoExtrapolation,
    );
    close(t.unwrap().value(1, 7.0).unwrap(), 4.0);
}

#[test]
fn bilinear_2d_values_and_gradient() {
    let m = matrix(&[&[0., 0., 1.], &[0., 0., 10.], &[2., 20., 40.]]);
    let t = Table2D::new(&m, Smoothness::LinearSegments, Extrapolation::LastTwoPoints).unwrap();
    close(t.value(1.0, 0.5).unwrap(), 17.5);
    close(t.value(2.0, 1.0).unwrap(), 40.0);
    close(t.derivative(1.0, 0.5, 1.0, 0.0).unwrap(), 12.5);
    close(t.derivative(1.0, 0.5, 0.0, 1.0).unwrap(), 15.0);
    close(t.value(4.0, 0.0).unwrap(), 40.0);
    let hold = Table2D::new(&m, Smoothness::LinearSegments, Extrapolation::HoldLastPoint);
    close(hold.unwrap().value(4.0, 0.0).unwrap(), 20.0);
    assert_eq!(t.minimum_abscissa(), [0.0, 0.0]);
    assert_eq!(t.maximum_abscissa(), [2.0, 1.0]);
}

fn time_table(
    rows: &[&[f64]],
    e: Extrapolation,
    start: f64,
    shift: f64,
    ev: TimeEvents,
) -> TimeTable {
    let options = TimeOptions {
        smoothness: Smoothness::LinearSegments,
        extrapolation: e,
        start_time: start,
        shift_time: shift,
        time_events: ev,
    };
    TimeTable::new(&matrix(rows), &[2], options).unwrap()
}

const JUMP: &[&[f64]] = &[&[0., 0.], &[1., 1.], &[1., 3.], &[2., 3.]];

#[test]
fn a_repeated_time_is_a_jump_with_an_event() {
    let t = time_table(
        JUMP,
        Extrapolation::HoldLastPoint,
        0.0,
        0.0,
        TimeEvents::Always,
    );
    close(t.value(1, 0.5, 1.0).unwrap(), 0.5);
    close(t.derivative(1, 0.5, 1.0, 2.0).unwrap(), 2.0);
    close(t.value(1, 1.0, 1.0).unwrap(), 1.0);
    close(t.value(1, 1.0, 2.0).unwrap(), 3.0);
    close(t.value(1, 5.0, f64::MAX).unwrap(), 3.0);
    close(t.next_event(0.0), 1.0);
    close(t.next_event(1.0), 2.0);
    assert_eq!(t.next_event(2.0), f64::MAX);
    let jumps = time_table(
        JUMP,
        Extrapolation::HoldLastPoint,
        0.0,
        0.0,
        TimeEvents::AtDiscontinuities,
    );
    close(jumps.next_event(0.0), 1.0);
    assert_eq!(jumps.next_event(1.0), f64::MAX);
}

#[test]
fn start_and_shift_times() {
    let t = time_table(
        JUMP,
        Extrapolation::LastTwoPoints,
        0.5,
        10.0,
        TimeEvents::Always,
    );
    close(t.value(1, 0.2, 0.5).unwrap(), 0.0);
    close(t.next_event(0.2), 0.5);
    close(t.value(1, 10.5, 11.0).unwrap(), 0.5);
    close(t.next_event(10.5), 11.0);
    // Before the table (shifted): the first two points continued.
    close(t.value(1, 9.0, 10.0).unwrap(), -1.0);
}

#[test]
fn periodic_time_table_repeats_its_events() {
    let rows: &[&[f64]] = &[&[0., 0.], &[1., 1.], &[2., 0.]];
    let t = time_table(rows, Extrapolation::Periodic, 0.0, 0.0, TimeEvents::Always);
    close(t.value(1, 2.5, 3.0).unwrap(), 0.5);
    close(t.value(1, 5.0, 5.0).unwrap(), 1.0);
    close(t.next_event(2.2), 3.0);
    close(t.next_event(3.5), 4.0);
}

fn real_matrix(rows: &[&[f64]]) -> Value {
    let m = matrix(rows);
    let elements = m.data.iter().map(|&x| Value::Real(x)).collect();
    Value::Array(Array::new(vec![m.rows, m.cols], elements).unwrap())
}

#[test]
fn the_c_functions_by_name() {
    let s = |x: &str| Value::String(x.into());
    let columns = Value::Array(Array::vector(vec![Value::Integer(2)]).unwrap());
    let table = real_matrix(&[&[0., 0.], &[2., 4.]]);
    let args = [
        s("NoName"),
        s("NoName"),
        table,
        Value::Integer(2),
        Value::Integer(2),
        columns,
        Value::Integer(1),
        Value::Integer(1),
        Value::Integer(2),
    ];
    let init = "ModelicaStandardTables_CombiTable1D_init3";
    assert!(external::is_table_function(init));
    assert!(!external::is_table_function("ModelicaStrings_length"));
    let Value::Integer(h) = external::call(init, &args).unwrap() else {
        panic!()
    };
    // An equal table gets the same handle.
    assert_eq!(external::call(init, &args).unwrap(), Value::Integer(h));
    let get = "ModelicaStandardTables_CombiTable1D_getValue";
    let y = external::call(
        get,
        &[Value::Real(h as f64), Value::Integer(1), Value::Real(1.5)],
    );
    assert_eq!(y.unwrap(), Value::Real(3.0));
    let mut on_file = args.clone();
    on_file[0] = s("data.txt");
    on_file[1] = s("tab1");
    let e = external::call(init, &on_file).unwrap_err();
    assert_eq!(
        e,
        TableError::File {
            file: "data.txt".into(),
            table: "tab1".into()
        }
    );
}
