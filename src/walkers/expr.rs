//! Arithmetic on named parameters, for walker files: `a + b`, `0.68 / (1 - 0.68)`,
//! `asin(7.25 / 144)`, `sqrt(I / m)`, `x^2`. Precedence: `^` over unary minus over `* /` over `+ -`.
//!
//! A recursive-descent parser, linear in the length of the text, with its nesting (brackets,
//! calls, unary minus, powers) limited to [`MAX_DEPTH`] so that no text overflows the stack.

use std::collections::HashMap;

/// Deepest nesting of brackets, function calls, unary minus and powers in one expression.
pub const MAX_DEPTH: usize = 100;

/// Evaluate `text` with the variables in `vars`; the error says what went wrong and where.
pub fn eval(text: &str, vars: &HashMap<&str, f64>) -> Result<f64, String> {
    let mut p = Parser { s: text.as_bytes(), i: 0, vars, depth: 0 };
    let v = p.sum()?;
    p.ws();
    if p.i < p.s.len() {
        return Err(format!("unexpected '{}' at column {} of '{text}'", p.s[p.i] as char, p.i + 1));
    }
    Ok(v)
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    vars: &'a HashMap<&'a str, f64>,
    depth: usize,
}

impl Parser<'_> {
    /// Run `f` one level deeper, or fail past [`MAX_DEPTH`].
    fn nested(&mut self, f: impl FnOnce(&mut Self) -> Result<f64, String>) -> Result<f64, String> {
        if self.depth >= MAX_DEPTH {
            return Err(format!(
                "the expression nests deeper than {MAX_DEPTH} levels (brackets, calls, unary minus or powers) at column {}",
                self.i + 1
            ));
        }
        self.depth += 1;
        let v = f(self);
        self.depth -= 1;
        v
    }
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn sum(&mut self) -> Result<f64, String> {
        let mut v = self.product()?;
        while let Some(op @ (b'+' | b'-')) = self.peek() {
            self.i += 1;
            let r = self.product()?;
            v = if op == b'+' { v + r } else { v - r };
        }
        Ok(v)
    }
    fn product(&mut self) -> Result<f64, String> {
        let mut v = self.unary()?;
        while let Some(op @ (b'*' | b'/')) = self.peek() {
            self.i += 1;
            let r = self.unary()?;
            v = if op == b'*' { v * r } else { v / r };
        }
        Ok(v)
    }
    fn unary(&mut self) -> Result<f64, String> {
        if self.peek() == Some(b'-') {
            self.i += 1;
            return Ok(-self.nested(Self::unary)?);
        }
        self.power()
    }
    fn power(&mut self) -> Result<f64, String> {
        let b = self.atom()?;
        if self.peek() == Some(b'^') {
            self.i += 1;
            let e = self.nested(Self::unary)?;
            return Ok(b.powf(e));
        }
        Ok(b)
    }
    fn atom(&mut self) -> Result<f64, String> {
        let start = self.i;
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let v = self.nested(Self::sum)?;
                if self.peek() != Some(b')') {
                    return Err(format!("missing ')' for the '(' at column {}", start + 1));
                }
                self.i += 1;
                Ok(v)
            }
            Some(ch) if ch.is_ascii_digit() || ch == b'.' => {
                let st = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_digit()
                        || self.s[self.i] == b'.'
                        || self.s[self.i] == b'e'
                        || self.s[self.i] == b'E'
                        || ((self.s[self.i] == b'-' || self.s[self.i] == b'+')
                            && matches!(self.s[self.i - 1], b'e' | b'E')))
                {
                    self.i += 1;
                }
                let t = std::str::from_utf8(&self.s[st..self.i]).unwrap_or("");
                t.parse().map_err(|_| format!("'{t}' is not a number"))
            }
            Some(ch) if ch.is_ascii_alphabetic() || ch == b'_' => {
                let st = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
                {
                    self.i += 1;
                }
                let name = std::str::from_utf8(&self.s[st..self.i]).unwrap_or("");
                if self.peek() == Some(b'(') {
                    let x = self.nested(Self::atom)?;
                    return match name {
                        "sqrt" => Ok(x.sqrt()),
                        "sin" => Ok(x.sin()),
                        "cos" => Ok(x.cos()),
                        "tan" => Ok(x.tan()),
                        "asin" => Ok(x.asin()),
                        "acos" => Ok(x.acos()),
                        "atan" => Ok(x.atan()),
                        _ => Err(format!(
                            "unknown function '{name}' (known: sqrt, sin, cos, tan, asin, acos, atan)"
                        )),
                    };
                }
                match name {
                    "pi" => Ok(std::f64::consts::PI),
                    _ => self.vars.get(name).copied().ok_or_else(|| {
                        let mut known: Vec<&str> = self.vars.keys().copied().collect();
                        known.sort_unstable();
                        format!("unknown parameter '{name}'; the file's parameters are: {}", known.join(", "))
                    }),
                }
            }
            Some(ch) => Err(format!("unexpected '{}' at column {}", ch as char, self.i + 1)),
            None => Err("the expression ends too early".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence_functions_and_errors() {
        let vars: HashMap<&str, f64> = [("a", 0.5), ("b", 2.0)].into_iter().collect();
        assert_eq!(eval("a + b * 3", &vars).unwrap(), 6.5);
        assert_eq!(eval("-(a - b)^2", &vars).unwrap(), -2.25);
        assert_eq!(eval("2^-1", &vars).unwrap(), 0.5);
        assert_eq!(eval("1.5e-1 * 2", &vars).unwrap(), 0.3);
        assert!((eval("asin(7.25 / 144)", &vars).unwrap() - (7.25f64 / 144.0).asin()).abs() < 1e-16);
        assert!(eval("a + c", &vars).unwrap_err().contains("unknown parameter 'c'"));
        assert!(eval("(a", &vars).unwrap_err().contains("missing ')'"));
        assert!(eval("a b", &vars).unwrap_err().contains("unexpected 'b'"));
    }

    // issue 12: 30,000 nested brackets, 20,000 nested calls and 10^6 chained unary minus or
    // `^` overflowed the stack
    #[test]
    fn issue_12_deep_nesting_is_an_error_not_a_crash() {
        let vars = HashMap::new();
        let n = 30_000;
        let deep = ["(".repeat(n), "1".into(), ")".repeat(n)].concat();
        assert!(eval(&deep, &vars).unwrap_err().contains("nests deeper than"));
        let calls = ["sin(".repeat(20_000), "1".into(), ")".repeat(20_000)].concat();
        assert!(eval(&calls, &vars).unwrap_err().contains("nests deeper than"));
        assert!(eval(&"-".repeat(1_000_000), &vars).unwrap_err().contains("nests deeper than"));
        assert!(eval(&"2^".repeat(1_000_000), &vars).unwrap_err().contains("nests deeper than"));
        let ok = ["(".repeat(MAX_DEPTH - 1), "2".into(), ")".repeat(MAX_DEPTH - 1)].concat();
        assert_eq!(eval(&ok, &vars).unwrap(), 2.0);
        // a long flat sum is fine
        let flat = vec!["1"; 100_000].join("+");
        assert_eq!(eval(&flat, &vars).unwrap(), 100_000.0);
    }
}
