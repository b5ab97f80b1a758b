//! The Modelica Standard Library's table functions, run natively: self-contained models that
//! declare their own external objects with the MSL's C names (no MSL needed), against
//! hand-computed values: linear and Akima interpolation, extrapolation, the derivative
//! function, a time table's jump as a time event at its time, and the errors.

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;

use run::{stop_at, try_run_text};

/// The external objects and functions as `Modelica.Blocks.Types` and `Tables.Internal`
/// declare them (shortened: Integer options instead of the enumerations).
const DECLARATIONS: &str = r#"
  class Table1D
    extends ExternalObject;
    function constructor
      input String tableName;
      input String fileName;
      input Real table[:, :];
      input Integer columns[:];
      input Integer smoothness;
      input Integer extrapolation = 2;
      input Boolean verboseRead = true;
      input String delimiter = ",";
      input Integer nHeaderLines = 0;
      output Table1D t;
    external "C" t = ModelicaStandardTables_CombiTable1D_init3(fileName, tableName, table,
      size(table, 1), size(table, 2), columns, size(columns, 1), smoothness, extrapolation,
      verboseRead, delimiter, nHeaderLines);
    end constructor;
    function destructor
      input Table1D t;
    external "C" ModelicaStandardTables_CombiTable1D_close(t);
    end destructor;
  end Table1D;
  class TimeTable
    extends ExternalObject;
    function constructor
      input String tableName;
      input String fileName;
      input Real table[:, :];
      input Real startTime;
      input Integer columns[:];
      input Integer smoothness;
      input Integer extrapolation;
      input Real shiftTime = 0.0;
      input Integer timeEvents = 1;
      input Boolean verboseRead = true;
      output TimeTable t;
    external "C" t = ModelicaStandardTables_CombiTimeTable_init2(fileName, tableName, table,
      size(table, 1), size(table, 2), startTime, columns, size(columns, 1), smoothness,
      extrapolation, shiftTime, timeEvents, verboseRead);
    end constructor;
    function destructor
      input TimeTable t;
    external "C" ModelicaStandardTables_CombiTimeTable_close(t);
    end destructor;
  end TimeTable;
  function value1D
    input Table1D t;
    input Integer icol;
    input Real u;
    output Real y;
  external "C" y = ModelicaStandardTables_CombiTable1D_getValue(t, icol, u);
  end value1D;
  function der1D
    input Table1D t;
    input Integer icol;
    input Real u;
    input Real der_u;
    output Real der_y;
  external "C" der_y = ModelicaStandardTables_CombiTable1D_getDerValue(t, icol, u, der_u);
  end der1D;
  function umax
    input Table1D t;
    output Real u;
  external "C" u = ModelicaStandardTables_CombiTable1D_maximumAbscissa(t);
  end umax;
  function timeValue
    input TimeTable t;
    input Integer icol;
    input Real timeIn;
    input Real nextTimeEvent;
    input Real preNextTimeEvent;
    output Real y;
  external "C" y = ModelicaStandardTables_CombiTimeTable_getValue(t, icol, timeIn,
    nextTimeEvent, preNextTimeEvent);
  end timeValue;
  function nextEvent
    input TimeTable t;
    input Real timeIn;
    output Real next;
  external "C" next = ModelicaStandardTables_CombiTimeTable_nextTimeEvent(t, timeIn);
  end nextEvent;
"#;

fn model(name: &str, body: &str) -> String {
    format!("model {name}\n{DECLARATIONS}{body}end {name};\n")
}

fn near(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} instead of {b}");
}

#[test]
fn linear_interpolation_of_two_columns_and_its_extrapolation() {
    let text = model(
        "Linear",
        r#"  parameter Real table[3, 3] = [0, 0, 10; 1, 2, 20; 3, 3, 0];
  parameter Table1D t = Table1D("NoName", "NoName", table, {2, 3}, 1, 2);
  parameter Real uMax = umax(t);
  Real y1 = value1D(t, 1, time);
  Real y2 = value1D(t, 2, time);
  Real x(start = 0, fixed = true);
  Real n[integer(uMax)] = ones(3);
equation
  der(x) = y1;
"#,
    );
    let r = try_run_text(&text, "Linear", &stop_at(4.0)).unwrap();
    // Column 2 through (0, 0), (1, 2), (3, 3); LastTwoPoints beyond 3: 3 + 0.5 (u - 3).
    let y1 = |t: f64| {
        if t <= 1.0 {
            2.0 * t
        } else {
            2.0 + 0.5 * (t - 1.0)
        }
    };
    // Column 3 through (0, 10), (1, 20), (3, 0), continued beyond 3.
    let y2 = |t: f64| {
        if t <= 1.0 {
            10.0 + 10.0 * t
        } else {
            20.0 - 10.0 * (t - 1.0)
        }
    };
    for (k, t) in r.time().into_iter().enumerate() {
        near(r.column("y1")[k], y1(t), 1e-12, &format!("y1({t})"));
        near(r.column("y2")[k], y2(t), 1e-12, &format!("y2({t})"));
    }
    // x = t^2 on [0, 1], then 1 + 2 (t - 1) + (t - 1)^2 / 4: x(3) = 6, x(4) = 9.25.
    near(r.last("x"), 9.25, 1e-4, "x(4)");
}

#[test]
fn akima_spline_and_the_derivative_function() {
    let text = model(
        "Akima",
        r#"  parameter Table1D t = Table1D("NoName", "NoName",
    [0, 0; 1, 0; 2, 1; 3, 1; 4, 1], {2}, 2, 2);
  Real u = 1.5 * time;
  Real y = value1D(t, 1, u);
  Real dy = der1D(t, 1, u, 1.5);
"#,
    );
    let r = try_run_text(&text, "Akima", &stop_at(1.0)).unwrap();
    let at = |name: &str, t: f64| r.column(name)[r.row_at(t)];
    // Akima's slopes at 0..4 are -0.5, 0.5, 0, 0, 0 (secants 0, 1, 0, 0): at u = 1.5
    // the cubic Hermite piece gives 1/2 + 1/16.
    near(at("y", 1.0), 0.5625, 1e-12, "y(u = 1.5)");
    // Its slope at u = 1.5 is 1.5 - 0.125 - 0 = 1.375, times du/dt = 1.5.
    near(at("dy", 1.0), 1.375 * 1.5, 1e-12, "dy(u = 1.5)");
    // u = 0 is a table point with slope -0.5.
    near(at("dy", 0.0), -0.75, 1e-12, "dy(u = 0)");
}

const TIME_TABLE_BODY: &str = r#"  parameter TimeTable t = TimeTable("NoName", "NoName",
    [0, 0; 1, 1; 1, 3; 2, 3], 0.0, {2}, 1, 1);
  discrete Real next(start = 0, fixed = true);
  Real y;
  discrete Real tJump(start = -1, fixed = true);
equation
  when {time >= pre(next), initial()} then
    next = nextEvent(t, time);
  end when;
  y = timeValue(t, 1, time, next, pre(next));
  when y > 2 then
    tJump = time;
  end when;
"#;

#[test]
fn a_repeated_time_is_a_jump_at_a_time_event() {
    let text = model("Jump", TIME_TABLE_BODY);
    let r = try_run_text(&text, "Jump", &stop_at(3.0)).unwrap();
    let (time, y) = (r.time(), r.column("y"));
    for (t, y) in time.iter().zip(&y) {
        let expected = if *t < 1.0 {
            *t
        } else if *t > 1.0 {
            3.0
        } else {
            *y
        };
        near(*y, expected, 1e-9, &format!("y({t})"));
    }
    // The jump is taken at the table's time, not found later by the step control.
    near(r.last("tJump"), 1.0, 1e-12, "time of the jump");
    assert!(
        time.iter().zip(&y).any(|(t, y)| *t == 1.0 && *y == 1.0),
        "left value at 1"
    );
    assert!(
        time.iter().zip(&y).any(|(t, y)| *t == 1.0 && *y == 3.0),
        "right value at 1"
    );
    // Held after the last point (extrapolation 1 = HoldLastPoint).
    near(r.last("y"), 3.0, 1e-12, "y(3)");
}

#[test]
fn an_abscissa_outside_a_table_without_extrapolation_is_an_error_naming_it() {
    let text = model(
        "Outside",
        r#"  parameter Table1D t = Table1D("NoName", "NoName", [0, 0; 1, 2], {2}, 1, 4);
  Real y = value1D(t, 1, 2 * time);
"#,
    );
    let e = try_run_text(&text, "Outside", &stop_at(1.0))
        .err()
        .expect("an error");
    assert!(e.contains("NoExtrapolation") && e.contains("[0, 1]"), "{e}");
}

#[test]
fn a_table_on_a_file_is_refused_naming_the_file() {
    let text = model(
        "OnFile",
        r#"  parameter Table1D t = Table1D("tab1", "data.txt", [0, 0; 1, 2], {2}, 1, 2);
  Real y = value1D(t, 1, time);
"#,
    );
    let e = try_run_text(&text, "OnFile", &stop_at(1.0))
        .err()
        .expect("an error");
    assert!(
        e.contains("E0481") && e.contains("data.txt") && e.contains("tab1"),
        "{e}"
    );
}
