//! Catalogue entries of stream connectors (E0464-E0466, spec 15) and expandable connectors
//! (E0467, spec 9.1.3).

use super::Explanation;

pub const ENTRIES: &[Explanation] = &[
    Explanation {
        code: "E0464",
        title: "a stream connector without exactly one flow variable",
        explanation: "A connector with a `stream` variable is a stream connector, and a stream \
                      connector has exactly one scalar `flow` variable (spec 15.1): all its \
                      stream variables are carried by that flow, which decides the direction \
                      `inStream` and `actualStream` read. A connector with no flow, with two \
                      flows or with an array of flows is refused.",
        example: "connector Port\n  Real p;\n  stream Real h;\nend Port;\n\nmodel A\n  \
                  Port port;\nequation\n  port.p = 1e5;\n  port.h = 1e3;\nend A;\n",
        fix: "Give the connector one scalar flow variable (`flow Real m_flow`), or split it \
              into one connector per flow.",
    },
    Explanation {
        code: "E0465",
        title: "inStream or actualStream of a variable that is not a stream",
        explanation: "`inStream(v)` and `actualStream(v)` take a variable `v` declared with the \
                      `stream` prefix in a connector (or an array of them): the value is \
                      computed from the connection set of `v` and the flow of its connector \
                      (spec 15.2, 15.3). A potential or flow variable, a local variable or an \
                      expression has no such meaning.",
        example: "connector Port\n  Real p;\n  flow Real m_flow;\n  stream Real h;\nend Port;\n\n\
                  model A\n  Port port;\n  Real x;\nequation\n  port.p = 1e5;\n  port.h = 1e3;\n  \
                  x = inStream(port.p);\nend A;\n",
        fix: "Apply the operator to the stream variable of the connector (`inStream(port.h)`); \
              a potential variable is read directly.",
    },
    Explanation {
        code: "E0466",
        title: "a stream variable connected to one that is not a stream",
        explanation: "`connect` matches the variables of two connectors by name, and a stream \
                      variable may only meet another stream variable (spec 9.3): a stream is \
                      the value carried out of a component, not a potential that is equal \
                      across the connection.",
        example: "connector Port\n  Real p;\n  flow Real m_flow;\n  stream Real h;\nend Port;\n\n\
                  connector Plain\n  Real p;\n  flow Real m_flow;\n  Real h;\nend Plain;\n\n\
                  model A\n  Port a;\n  Plain b;\nequation\n  connect(a, b);\n  a.p = 1e5;\n  \
                  a.h = 1e3;\n  b.h = 2e3;\nend A;\n",
        fix: "Declare the variable `stream` in both connectors, or connect connectors of the \
              same kind.",
    },
    Explanation {
        code: "E0467",
        title: "a flow variable in an expandable connector",
        explanation: "An expandable connector (a bus) shall not contain a component declared \
                      with the prefix `flow` (spec 9.1.3): its elements are signals whose \
                      connections make them equal. It may hold ordinary connectors, and those \
                      may have flows.",
        example: "expandable connector Bus\n  Real v;\n  flow Real i;\nend Bus;\n\nmodel A\n  \
                  Bus bus;\nequation\n  bus.v = 1;\nend A;\n",
        fix: "Put the flow in a connector of its own (`connector Pin Real v; flow Real i; end \
              Pin;`) and declare a component of that connector in the bus.",
    },
];
