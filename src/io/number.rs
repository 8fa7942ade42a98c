//! Numbers as text: the shortest form that reads back to the same `f64`, bounded in length.

/// The shortest decimal that parses back to `v` exactly: plain for `1e-5 <= |v| < 1e16`
/// (`0.09576`, `0.3`, `12`), scientific otherwise (`1e308`, `5e-324`, `2.5e-7`), so no number
/// is longer than 24 characters; `inf`, `-inf` and `NaN` for the others.
pub fn shortest(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf".into() } else { "-inf".into() }
    } else if v == 0.0 || (1e-5..1e16).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// The value nearest `from + i (to - from) / (n - 1)` written with no more decimals than the
/// grid's ends and step need, so that a grid from 0.1 to 0.5 in steps of 0.1 holds 0.3 and
/// not 0.30000000000000004.
pub fn grid_value(from: f64, to: f64, i: usize, n: usize) -> f64 {
    if n < 2 {
        return from;
    }
    let v = from + i as f64 * (to - from) / (n - 1) as f64;
    let step = (to - from) / (n - 1) as f64;
    let decimals = [from, to, step].iter().map(|&x| decimals_of(x)).max().unwrap_or(0);
    if decimals > 15 || !v.is_finite() {
        return v;
    }
    let rounded: f64 = format!("{v:.decimals$}").parse().unwrap_or(v);
    // rounding to the grid's precision must not move a value by more than the round-off
    if (rounded - v).abs() <= 1e-9 * step.abs().max(f64::MIN_POSITIVE) { rounded } else { v }
}

/// Decimal places in the shortest form of `x` (0 for whole numbers; 99 when it has none).
fn decimals_of(x: f64) -> usize {
    let s = format!("{x:e}");
    let Some((mantissa, exp)) = s.split_once('e') else { return 99 };
    let Ok(exp) = exp.parse::<i32>() else { return 99 };
    let digits = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
    (digits - exp).max(0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortest_round_trips_and_stays_short() {
        for v in [0.09576, 0.3, 1e308, 5e-324, -2.5e-7, 0.05235987755982989, 12.0, -0.0, f64::MAX, 1e16, 1e-5]
        {
            let s = shortest(v);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(shortest(1e308), "1e308");
        assert_eq!(shortest(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(shortest(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn grid_values_are_the_decimals_meant() {
        let g: Vec<f64> = (0..5).map(|i| grid_value(0.1, 0.5, i, 5)).collect();
        assert_eq!(g, [0.1, 0.2, 0.3, 0.4, 0.5]);
        assert_eq!(grid_value(0.0, 0.09576, 1, 2), 0.09576);
        // a step with no short decimal form keeps the computed value
        let third = grid_value(0.0, 1.0, 1, 4);
        assert_eq!(third, 1.0 / 3.0);
    }
}
