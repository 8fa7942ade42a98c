//! Documented output against actual output: text exact (runs of spaces inside a line count as
//! one), numbers within a tolerance, a line `...` standing for any number of lines and `[..]`
//! inside a line for any text.

/// A line whose only content is this stands for any number of output lines.
pub const ELISION: &str = "...";
/// Inside a line, this stands for any text (a time that changes from run to run).
pub const ANY_TEXT: &str = "[..]";

/// Relative tolerance for every number.
pub const REL_TOL: f64 = 1e-9;
/// Absolute tolerance: numbers this close are both round-off (an imbalance of 4e-12, a zero
/// eigenvalue printed as -3e-15).
pub const ABS_TOL: f64 = 1e-10;
/// Numbers printed with at least this many significant digits may also differ by one unit in
/// their last digit.
pub const LAST_DIGIT_FROM: usize = 5;

pub fn is_elision(line: &str) -> bool {
    line.trim() == ELISION
}

#[derive(Debug, PartialEq)]
enum Token<'a> {
    Text(&'a str),
    Number(&'a str),
}

/// Splits a line into text and numbers; runs of whitespace become one space.
fn tokens(line: &str) -> Vec<Token<'_>> {
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut text_start = 0;
    let mut i = 0;
    while i < b.len() {
        let starts_number = b[i].is_ascii_digit()
            || ((b[i] == b'-' || b[i] == b'+') && i + 1 < b.len() && b[i + 1].is_ascii_digit());
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.');
        if starts_number && !after_word {
            let end = number_end(b, i);
            if text_start < i {
                out.push(Token::Text(&line[text_start..i]));
            }
            out.push(Token::Number(&line[i..end]));
            i = end;
            text_start = end;
        } else {
            i += 1;
        }
    }
    if text_start < b.len() {
        out.push(Token::Text(&line[text_start..]));
    }
    out
}

fn number_end(b: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    let digits = |i: &mut usize| {
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
    };
    digits(&mut i);
    if i + 1 < b.len() && b[i] == b'.' && b[i + 1].is_ascii_digit() {
        i += 1;
        digits(&mut i);
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'-' || b[j] == b'+') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            i = j;
            digits(&mut i);
        }
    }
    i
}

/// One unit in the last printed digit of `s`, when it has enough significant digits.
fn last_digit_unit(s: &str) -> Option<f64> {
    let (mantissa, exponent) = match s.find(['e', 'E']) {
        Some(k) => (&s[..k], s[k + 1..].parse::<i32>().ok()?),
        None => (s, 0),
    };
    let decimals = mantissa.find('.').map_or(0, |k| mantissa.len() - k - 1) as i32;
    let significant =
        mantissa.trim_start_matches(['-', '+', '0', '.']).chars().filter(char::is_ascii_digit).count();
    (significant >= LAST_DIGIT_FROM).then(|| 10f64.powi(exponent - decimals))
}

fn numbers_agree(expected: &str, actual: &str) -> bool {
    if expected == actual {
        return true;
    }
    let is_integer = !expected.contains(['.', 'e', 'E']) && !actual.contains(['.', 'e', 'E']);
    if is_integer {
        return false;
    }
    let (Ok(e), Ok(a)) = (expected.parse::<f64>(), actual.parse::<f64>()) else { return false };
    let tol = (REL_TOL * e.abs()).max(ABS_TOL).max(last_digit_unit(expected).unwrap_or(0.0) * (1.0 + 1e-9));
    (a - e).abs() <= tol
}

fn text_agrees(expected: &str, actual: &str) -> bool {
    let squash = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let (e, a) = (squash(expected), squash(actual));
    // a space at either end of a piece is part of the layout, not of the text
    e == a && (expected.starts_with(char::is_whitespace) == actual.starts_with(char::is_whitespace))
}

/// Does one documented line (not an elision) describe one actual line?
pub fn line_matches(expected: &str, actual: &str) -> bool {
    let (expected, actual) = (expected.trim_end(), actual.trim_end());
    if expected.contains(ANY_TEXT) {
        return wildcard_matches(expected, actual);
    }
    let indent = |s: &str| s.len() - s.trim_start().len();
    if indent(expected) != indent(actual) {
        return false;
    }
    let (e, a) = (tokens(expected.trim_start()), tokens(actual.trim_start()));
    e.len() == a.len()
        && e.iter().zip(&a).all(|pair| match pair {
            (Token::Number(x), Token::Number(y)) => numbers_agree(x, y),
            (Token::Text(x), Token::Text(y)) => text_agrees(x, y),
            _ => false,
        })
}

/// `[..]` matches any text; the pieces between must appear in order, exactly.
fn wildcard_matches(expected: &str, actual: &str) -> bool {
    let pieces: Vec<&str> = expected.split(ANY_TEXT).collect();
    let (first, last) = (pieces[0], pieces[pieces.len() - 1]);
    if !actual.starts_with(first) || actual.len() < first.len() + last.len() || !actual.ends_with(last) {
        return false;
    }
    let mut rest = &actual[first.len()..actual.len() - last.len()];
    for piece in &pieces[1..pieces.len() - 1] {
        match rest.find(piece) {
            Some(k) => rest = &rest[k + piece.len()..],
            None => return false,
        }
    }
    true
}

/// Does the documented output (with elisions) describe the actual output?
pub fn block_matches(expected: &[String], actual: &[String]) -> bool {
    let (n, m) = (expected.len(), actual.len());
    // ok[i][j]: expected[i..] matches actual[j..]
    let mut ok = vec![vec![false; m + 1]; n + 1];
    ok[n][m] = true;
    for i in (0..n).rev() {
        for j in (0..=m).rev() {
            ok[i][j] = if is_elision(&expected[i]) {
                ok[i + 1][j] || (j < m && ok[i][j + 1])
            } else {
                j < m && ok[i + 1][j + 1] && line_matches(&expected[i], &actual[j])
            };
        }
    }
    ok[0][0]
}

/// A line's shape: its text with every number replaced, for pairing a changed line with the
/// line it became.
fn shape(line: &str) -> String {
    tokens(line.trim_end())
        .iter()
        .map(|t| match t {
            Token::Text(s) => s.split_whitespace().collect::<Vec<_>>().join(" "),
            Token::Number(_) => "#".to_string(),
        })
        .collect()
}

/// How documented and actual lines pair up: the longest common subsequence of line shapes
/// (elisions pair with nothing).
fn pairs(expected: &[String], actual: &[String]) -> Vec<(usize, usize)> {
    let (n, m) = (expected.len(), actual.len());
    let es: Vec<Option<String>> = expected.iter().map(|l| (!is_elision(l)).then(|| shape(l))).collect();
    let as_: Vec<String> = actual.iter().map(|l| shape(l)).collect();
    let mut len = vec![vec![0usize; m + 1]; n + 1];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            len[i][j] = if es[i].as_deref() == Some(as_[j].as_str()) {
                len[i + 1][j + 1] + 1
            } else {
                len[i + 1][j].max(len[i][j + 1])
            };
        }
    }
    let (mut i, mut j, mut out) = (0, 0, Vec::new());
    while i < n && j < m {
        if es[i].as_deref() == Some(as_[j].as_str()) && len[i][j] == len[i + 1][j + 1] + 1 {
            out.push((i, j));
            i += 1;
            j += 1;
        } else if len[i + 1][j] >= len[i][j + 1] {
            i += 1;
        } else {
            j += 1;
        }
    }
    out
}

/// The documented output rewritten from the actual output: paired lines take the actual text,
/// an elision keeps standing for the actual lines between the same pairs (and is dropped where
/// there are none), and lines that appeared or vanished are added or dropped.
pub fn bless(expected: &[String], actual: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    let (mut i0, mut j0) = (0, 0);
    let mut anchors = pairs(expected, actual);
    anchors.push((expected.len(), actual.len()));
    for (i, j) in anchors {
        match expected[i0..i].iter().find(|l| is_elision(l)) {
            Some(elision) if j > j0 => out.push(elision.clone()),
            Some(_) => {} // it stands for no line now
            None => out.extend(actual[j0..j].iter().cloned()),
        }
        if i < expected.len() {
            out.push(actual[j].clone());
        }
        (i0, j0) = (i + 1, j + 1);
    }
    out
}

/// A readable difference: `-` documented, `+` actual, with the documented line numbers
/// (`first_line` is the 1-based line of `expected[0]` in its file).
pub fn diff(expected: &[String], actual: &[String], first_line: usize) -> String {
    let mut out = String::new();
    let (mut i0, mut j0) = (0, 0);
    let mut anchors = pairs(expected, actual);
    anchors.push((expected.len(), actual.len()));
    for (i, j) in anchors {
        let elided = expected[i0..i].iter().any(|l| is_elision(l));
        for (k, l) in expected[i0..i].iter().enumerate() {
            if !is_elision(l) {
                out += &format!("{:>5} - {l}\n", first_line + i0 + k);
            }
        }
        if elided {
            out += &format!("        (... stands for {} lines)\n", j - j0);
        } else {
            for l in &actual[j0..j] {
                out += &format!("      + {l}\n");
            }
        }
        if i < expected.len() {
            if line_matches(&expected[i], &actual[j]) {
                out += &format!("{:>5}   {}\n", first_line + i, expected[i]);
            } else {
                out += &format!("{:>5} - {}\n      + {}\n", first_line + i, expected[i], actual[j]);
            }
        }
        (i0, j0) = (i + 1, j + 1);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(s: &[&str]) -> Vec<String> {
        s.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn numbers_match_to_the_last_digit_and_text_exactly() {
        assert!(line_matches("  theta  0.1939373700  rad", "  theta  0.1939373701  rad"));
        assert!(!line_matches("  theta  0.1939373700  rad", "  theta  0.1939373702  rad"));
        assert!(!line_matches("  theta  0.1939373700  rad", "  theta  0.1939373700  deg"));
        assert!(!line_matches("walked all 2000 steps", "walked all 2001 steps"));
        assert!(!line_matches("gait-1 gait", "gait-2 gait"));
        assert!(line_matches("imbalance = 4.466e-12", "imbalance = -1.2e-11"));
        assert!(line_matches("-3.452824e-15 +0.0i", "5.3e-18 +0.0i"));
        assert!(!line_matches("slope = 0.009", "slope = 0.010"));
        assert!(line_matches("a   b", "a b"));
        assert!(!line_matches("  a", "a"));
        assert!(line_matches("took [..] s", "took 0.32 s"));
        assert!(!line_matches("took [..] s", "took 0.32 ms"));
    }

    #[test]
    fn an_elision_stands_for_any_number_of_lines() {
        let e = v(&["a 1", "  ...", "d 4"]);
        assert!(block_matches(&e, &v(&["a 1", "d 4"])));
        assert!(block_matches(&e, &v(&["a 1", "b", "c", "d 4"])));
        assert!(!block_matches(&e, &v(&["a 1", "b", "c"])));
        assert!(!block_matches(&v(&["a 1"]), &v(&["a 1", "b"])));
    }

    #[test]
    fn blessing_keeps_elisions_and_takes_the_new_lines() {
        let e = v(&["head", "x 1.0000000000", "  ...", "tail 7"]);
        let a = v(&["head", "new line", "x 1.5000000000", "b", "c", "tail 8"]);
        let b = bless(&e, &a);
        assert_eq!(b, v(&["head", "new line", "x 1.5000000000", "  ...", "tail 8"]));
        let picked = v(&["  ...", "a", "  ...", "c", "  ..."]);
        assert_eq!(bless(&picked, &v(&["a", "b", "c"])), v(&["a", "  ...", "c"]));
        assert!(block_matches(&b, &a));
        assert!(diff(&e, &a, 10).contains("   11 - x 1.0000000000\n      + x 1.5000000000"));
    }
}
