//! Measures of one run: `NAME=EXPR` where EXPR combines `mean(v)`, `integral(v)`, `min(v)`,
//! `max(v)` and `final(v)` of result variables with numbers, `+ - * /` and parentheses
//! (`--measure swing='max(x) - min(x)'`). Each is taken over the whole run or over a window
//! at its end (the last K periods of a periodic steady state). Reads the measure text and
//! the result rows; changes nothing.

use crate::diagnostics::ToolError;

/// What a measure takes of one variable over the window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Mean,
    Integral,
    Min,
    Max,
    Final,
}

impl Kind {
    fn named(name: &str) -> Option<Kind> {
        Some(match name {
            "mean" => Kind::Mean,
            "integral" => Kind::Integral,
            "min" => Kind::Min,
            "max" => Kind::Max,
            "final" => Kind::Final,
            _ => return None,
        })
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Node {
    Number(f64),
    /// Index into [`Measure::calls`].
    Call(usize),
    Neg(Box<Node>),
    Binary(char, Box<Node>, Box<Node>),
}

/// One `--measure`: its column name, and the expression over its calls.
#[derive(Clone, Debug, PartialEq)]
pub struct Measure {
    pub name: String,
    /// The calls of the expression: what it takes of which variable.
    pub calls: Vec<(Kind, String)>,
    root: Node,
}

/// Parses `NAME=EXPR`, or a bare `EXPR` (named by its own text).
pub fn parse_measure(text: &str) -> Result<Measure, ToolError> {
    let (name, expr) = match text.split_once('=') {
        Some((name, expr)) => (name.trim(), expr),
        None => (text.trim(), text),
    };
    let bad = |why: String| {
        ToolError::new("E0603", format!("--measure `{text}`: {why}")).with_note(
            "a measure is NAME=EXPR, EXPR of mean(v), integral(v), min(v), max(v), final(v), numbers, + - * / and parentheses",
        )
    };
    if name.is_empty() {
        return Err(bad("the name is empty".into()));
    }
    let mut parser = Parser {
        text: expr.as_bytes(),
        at: 0,
        calls: Vec::new(),
    };
    let root = parser.expression().map_err(bad)?;
    parser.skip_space();
    if parser.at < parser.text.len() {
        return Err(bad(format!("unexpected `{}`", &expr[parser.at..])));
    }
    if parser.calls.is_empty() {
        return Err(bad(
            "it takes nothing of the results (no mean(v), max(v), ...)".into(),
        ));
    }
    Ok(Measure {
        name: name.to_string(),
        calls: parser.calls,
        root,
    })
}

struct Parser<'t> {
    text: &'t [u8],
    at: usize,
    calls: Vec<(Kind, String)>,
}

type Parsed = Result<Node, String>;

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self.text.get(self.at).is_some_and(u8::is_ascii_whitespace) {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_space();
        self.text.get(self.at).copied()
    }

    fn expression(&mut self) -> Parsed {
        let mut lhs = self.term()?;
        while let Some(op @ (b'+' | b'-')) = self.peek() {
            self.at += 1;
            lhs = Node::Binary(op as char, Box::new(lhs), Box::new(self.term()?));
        }
        Ok(lhs)
    }

    fn term(&mut self) -> Parsed {
        let mut lhs = self.unary()?;
        while let Some(op @ (b'*' | b'/')) = self.peek() {
            self.at += 1;
            lhs = Node::Binary(op as char, Box::new(lhs), Box::new(self.unary()?));
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Parsed {
        match self.peek() {
            Some(b'-') => {
                self.at += 1;
                Ok(Node::Neg(Box::new(self.unary()?)))
            }
            Some(b'(') => {
                self.at += 1;
                let inner = self.expression()?;
                self.expect(b')')?;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() => self.call(),
            Some(c) => Err(format!("unexpected `{}`", c as char)),
            None => Err("the expression ends too early".into()),
        }
    }

    fn expect(&mut self, c: u8) -> Result<(), String> {
        if self.peek() == Some(c) {
            self.at += 1;
            Ok(())
        } else {
            Err(format!("expected `{}`", c as char))
        }
    }

    fn number(&mut self) -> Parsed {
        let start = self.at;
        let exponent = |t: &[u8], i: usize| matches!(t.get(i), Some(b'e' | b'E'));
        while let Some(&c) = self.text.get(self.at) {
            let sign_of_exponent = (c == b'+' || c == b'-') && exponent(self.text, self.at - 1);
            if c.is_ascii_digit() || c == b'.' || c == b'e' || c == b'E' || sign_of_exponent {
                self.at += 1;
            } else {
                break;
            }
        }
        let text = String::from_utf8_lossy(&self.text[start..self.at]);
        text.parse()
            .map(Node::Number)
            .map_err(|_| format!("`{text}` is not a number"))
    }

    fn call(&mut self) -> Parsed {
        let start = self.at;
        while self
            .text
            .get(self.at)
            .is_some_and(u8::is_ascii_alphanumeric)
        {
            self.at += 1;
        }
        let name = String::from_utf8_lossy(&self.text[start..self.at]).into_owned();
        let kind = Kind::named(&name).ok_or_else(|| {
            format!("`{name}` is not a measure (mean, integral, min, max, final)")
        })?;
        self.expect(b'(')?;
        let variable = self.argument()?;
        self.calls.push((kind, variable));
        Ok(Node::Call(self.calls.len() - 1))
    }

    /// The variable's name: everything up to the `)` that closes the call, so `der(x)` and
    /// `p[1,2]` are names too.
    fn argument(&mut self) -> Result<String, String> {
        let start = self.at;
        let mut depth = 0;
        while let Some(&c) = self.text.get(self.at) {
            match c {
                b'(' | b'[' => depth += 1,
                b']' => depth -= 1,
                b')' if depth == 0 => break,
                b')' => depth -= 1,
                _ => {}
            }
            self.at += 1;
        }
        let name = String::from_utf8_lossy(&self.text[start..self.at])
            .trim()
            .to_string();
        self.expect(b')')?;
        if name.is_empty() {
            return Err("a measure of no variable: write e.g. mean(p)".into());
        }
        Ok(name)
    }
}

impl Measure {
    /// The value, given the value of each call (in the order of [`Measure::calls`]).
    pub fn evaluate(&self, calls: &[f64]) -> f64 {
        eval(&self.root, calls)
    }

    /// The measure is one call, perhaps scaled by numbers: it has that call's unit.
    pub fn single_call(&self) -> Option<(Kind, &str)> {
        match &self.root {
            Node::Call(i) => Some((self.calls[*i].0, &self.calls[*i].1)),
            _ => None,
        }
    }
}

fn eval(node: &Node, calls: &[f64]) -> f64 {
    match node {
        Node::Number(x) => *x,
        Node::Call(i) => calls[*i],
        Node::Neg(e) => -eval(e, calls),
        Node::Binary(op, a, b) => {
            let (a, b) = (eval(a, calls), eval(b, calls));
            match op {
                '+' => a + b,
                '-' => a - b,
                '*' => a * b,
                _ => a / b,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expressions_of_measures_follow_precedence() {
        let m = parse_measure("swing = (max(x) - min(x)) / 2 + 1e-1*final(der(x))").unwrap();
        assert_eq!(m.name, "swing");
        assert_eq!(
            m.calls,
            vec![
                (Kind::Max, "x".to_string()),
                (Kind::Min, "x".to_string()),
                (Kind::Final, "der(x)".to_string())
            ]
        );
        assert_eq!(m.evaluate(&[5.0, 1.0, 10.0]), 3.0);
        let bare = parse_measure("mean(p[1,2])").unwrap();
        assert_eq!(bare.name, "mean(p[1,2])");
        assert_eq!(bare.single_call(), Some((Kind::Mean, "p[1,2]")));
    }

    #[test]
    fn bad_measures_are_errors_with_their_code() {
        for text in [
            "m=",
            "m=avg(x)",
            "m=mean(x",
            "m=mean()",
            "m=2*3",
            "m=mean(x) mean(y)",
            "=mean(x)",
        ] {
            assert_eq!(parse_measure(text).unwrap_err().code, "E0603", "{text}");
        }
    }
}
