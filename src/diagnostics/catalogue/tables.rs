//! Catalogue entries of the Modelica Standard Library's table functions, run natively
//! (E0480-E0481).

use super::Explanation;

/// A minimal external object of a 1-D table, declared as the MSL declares it.
macro_rules! table_model {
    ($file:literal, $extrapolation:literal, $use:literal) => {
        concat!(
            "model Lookup\n",
            "  class Table\n    extends ExternalObject;\n    function constructor\n",
            "      input String tableName;\n      input String fileName;\n",
            "      input Real table[:, :];\n      input Integer columns[:];\n",
            "      input Integer smoothness;\n      input Integer extrapolation;\n",
            "      output Table t;\n",
            "    external \"C\" t = ModelicaStandardTables_CombiTable1D_init2(fileName, tableName, table,\n",
            "      size(table, 1), size(table, 2), columns, size(columns, 1), smoothness, extrapolation, false);\n",
            "    end constructor;\n    function destructor\n      input Table t;\n",
            "    external \"C\" ModelicaStandardTables_CombiTable1D_close(t);\n",
            "    end destructor;\n  end Table;\n",
            "  function value\n    input Table t;\n    input Integer icol;\n    input Real u;\n",
            "    output Real y;\n",
            "  external \"C\" y = ModelicaStandardTables_CombiTable1D_getValue(t, icol, u);\n",
            "  end value;\n",
            "  parameter Table t = Table(", $file, ", [0, 0; 1, 2], {2}, 1, ", $extrapolation, ");\n",
            $use,
            "end Lookup;\n"
        )
    };
}

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0480",
        title: "table look-up failed",
        explanation: "A table function of the Modelica Standard Library (`ModelicaStandardTables_...`, \
                  which hydrosim runs natively instead of the C code) refused its arguments: the \
                  table matrix has too few rows or columns, its abscissae do not increase, a column \
                  number or output index is out of range, or the abscissa lies outside a table \
                  whose extrapolation is `NoExtrapolation`. The message says which, with the values.",
        example: table_model!(
            "\"NoName\", \"NoName\"",
            "4",
            "  Real n[integer(value(t, 1, 5.0))];\n"
        ),
        fix: "Extend the table over the range the model uses, or choose another extrapolation \
              (`HoldLastPoint`, `LastTwoPoints`, `Periodic`).",
    },
    Explanation {
        code: "E0481",
        title: "table on a file",
        explanation: "A table of the Modelica Standard Library is to be read from a file \
                  (`tableOnFile = true`, `fileName`) or from a `usertab` function (a table name \
                  without a file). hydrosim runs the tables natively and reads only tables given \
                  in the model so far.",
        example: table_model!(
            "\"tab1\", \"data.txt\"",
            "2",
            "  Real y = value(t, 1, time);\n"
        ),
        fix: "Give the table in the model: `table = [...]` with `tableOnFile = false`.",
    },
];
