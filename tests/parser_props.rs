//! Property tests of the parsers (issue 12): expressions, `--set` values and walker files
//! never panic on any text, and what they accept is what was written.

use ambler::walkers::{FILE_MODELS, ParamSpec, WalkerFile, eval_expression};
use proptest::prelude::*;
use std::collections::HashMap;

/// An expression tree, written fully bracketed, with its value computed directly.
#[derive(Clone, Debug)]
enum Expr {
    Num(f64),
    Var(usize),
    Neg(Box<Expr>),
    Bin(Box<Expr>, char, Box<Expr>),
    Call(&'static str, Box<Expr>),
}

const VARS: [(&str, f64); 3] = [("a", 0.5), ("b_2", 2.0), ("mT", 10.0)];

impl Expr {
    fn text(&self) -> String {
        match self {
            Expr::Num(v) => format!("{v:?}"),
            Expr::Var(i) => VARS[*i].0.to_string(),
            Expr::Neg(e) => format!("-({})", e.text()),
            Expr::Bin(l, op, r) => format!("({}) {op} ({})", l.text(), r.text()),
            Expr::Call(f, e) => format!("{f}({})", e.text()),
        }
    }
    fn value(&self) -> f64 {
        match self {
            Expr::Num(v) => *v,
            Expr::Var(i) => VARS[*i].1,
            Expr::Neg(e) => -e.value(),
            Expr::Bin(l, op, r) => {
                let (l, r) = (l.value(), r.value());
                match op {
                    '+' => l + r,
                    '-' => l - r,
                    '*' => l * r,
                    '/' => l / r,
                    _ => l.powf(r),
                }
            }
            Expr::Call(f, e) => {
                let x = e.value();
                match *f {
                    "sqrt" => x.sqrt(),
                    "sin" => x.sin(),
                    "cos" => x.cos(),
                    "atan" => x.atan(),
                    _ => x.tan(),
                }
            }
        }
    }
}

fn expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![(0.0f64..1e6).prop_map(Expr::Num), (0usize..3).prop_map(Expr::Var)];
    leaf.prop_recursive(6, 64, 2, |inner| {
        prop_oneof![
            inner.clone().prop_map(|e| Expr::Neg(Box::new(e))),
            (inner.clone(), prop::sample::select(vec!['+', '-', '*', '/', '^']), inner.clone())
                .prop_map(|(l, op, r)| Expr::Bin(Box::new(l), op, Box::new(r))),
            (prop::sample::select(vec!["sqrt", "sin", "cos", "atan", "tan"]), inner)
                .prop_map(|(f, e)| Expr::Call(f, Box::new(e))),
        ]
    })
}

fn vars() -> HashMap<&'static str, f64> {
    VARS.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn expressions_evaluate_as_written(e in expr()) {
        let got = eval_expression(&e.text(), &vars()).unwrap();
        let want = e.value();
        prop_assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()), "{} = {got}, not {want}", e.text());
    }

    #[test]
    fn any_text_is_a_value_or_an_error(text in "[-+*/^()., 0-9a-zA-Z_eE]{0,80}") {
        let _ = eval_expression(&text, &vars());
    }

    #[test]
    fn deep_text_is_an_error_not_a_crash(open in 0usize..5000, minus in 0usize..5000) {
        let text = format!("{}{}1{}", "-".repeat(minus), "(".repeat(open), ")".repeat(open));
        match eval_expression(&text, &vars()) {
            Ok(v) => prop_assert_eq!(v.abs(), 1.0),
            Err(m) => prop_assert!(m.contains("nests deeper"), "{}", m),
        }
    }

    #[test]
    fn set_values_are_in_range_or_refused(text in prop_oneof![
        "[-+0-9.eEinfaNdgr]{0,24}",
        any::<f64>().prop_map(|v| v.to_string()),
        any::<f64>().prop_map(|v| format!("{v:e}deg")),
    ]) {
        let specs = [
            ParamSpec::angle("slope", 0.01, ""),
            ParamSpec::non_negative("work", "J", f64::INFINITY, ""),
            ParamSpec { name: "m", unit: "kg", default: 1.0, min: 0.0, max: f64::INFINITY, open: true, kind: ambler::walkers::ParamKind::Real, description: "" },
        ];
        for spec in specs {
            if let Ok(v) = spec.parse(&text) {
                prop_assert!(v.is_finite() && v >= spec.min && v <= spec.max, "{text} gave {v}");
                prop_assert!(v == 0.0 || v.abs() >= f64::MIN_POSITIVE, "{text} gave subnormal {v}");
            }
        }
    }

    #[test]
    fn shortest_numbers_read_back(v in any::<f64>()) {
        let s = ambler::io::shortest(v);
        prop_assert!(s.len() <= 24, "{s}");
        if v.is_finite() {
            prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
    }

    #[test]
    fn mutated_walker_files_parse_or_fail_cleanly(
        which in 0usize..FILE_MODELS.len(),
        cut in 0usize..10_000,
        line in 0usize..400,
        insert in "[\\[\\]=\"a-z0-9._ -]{0,30}",
    ) {
        let text = FILE_MODELS[which].1;
        let mut lines: Vec<&str> = text.lines().collect();
        let k = line % lines.len();
        lines.insert(k, &insert);
        let mutated = lines.join("\n");
        let mut end = cut.min(mutated.len());
        while !mutated.is_char_boundary(end) {
            end -= 1;
        }
        for t in [&mutated[..], &mutated[..end]] {
            if let Err(e) = WalkerFile::parse("m.toml", t) {
                let m = e.to_string();
                prop_assert!(!m.contains("field '(file)'"), "{m}");
            }
        }
    }
}
