//! What a design search varies and what it requires: parameter bounds and constraints on
//! measures, parsed from `NAME=LO:HI` and `MEASURE>VALUE`.

use super::DesignError;
use super::quantity::Quantity;
use crate::error::Result;
use crate::walkers::{ParamKind, Walker};

/// A parameter varied over `[lo, hi]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
}

impl Variable {
    /// `NAME=LO:HI`, checked against the parameter's valid range in `walker`.
    pub fn parse<W: Walker<N>, const N: usize>(walker: &W, text: &str) -> Result<Variable> {
        let Some((name, range)) = text.split_once('=') else {
            return Err(DesignError::VaryNotAssignment { text: text.into() }.into());
        };
        let name = name.trim();
        let Some((lo, hi)) = range.split_once(':') else {
            return Err(DesignError::VaryNotRange { text: text.into(), range: range.into() }.into());
        };
        let params = walker.params();
        let Some(spec) = params.specs.iter().find(|s| s.name == name) else {
            // the walker's own message lists its parameters
            return Err(walker
                .with_param(name, 0.0)
                .err()
                .unwrap_or_else(|| DesignError::NoParameter { name: name.into() }.into()));
        };
        if spec.kind == ParamKind::Integer {
            return Err(DesignError::WholeNumber { name: name.into() }.into());
        }
        let lo = spec.parse(lo)?;
        let hi = spec.parse(hi)?;
        if lo >= hi {
            return Err(DesignError::EmptyRange { text: text.into(), lo, hi }.into());
        }
        Ok(Variable { name: name.into(), lo, hi })
    }

    /// The parameter's value in `walker`.
    pub fn value<W: Walker<N>, const N: usize>(&self, walker: &W) -> f64 {
        walker.params().pairs().iter().find(|(n, _)| *n == self.name).map_or(f64::NAN, |(_, v)| *v)
    }
}

/// Which side of its bound a constrained measure must lie.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    Above,
    Below,
}

/// `quantity > bound` or `quantity < bound`.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub quantity: Quantity,
    pub relation: Relation,
    pub bound: f64,
}

impl Constraint {
    /// `MEASURE>VALUE` or `MEASURE<VALUE` (`>=` and `<=` read the same).
    pub fn parse(text: &str) -> Result<Constraint> {
        let (name, relation, value) = if let Some((n, v)) = text.split_once('>') {
            (n, Relation::Above, v)
        } else if let Some((n, v)) = text.split_once('<') {
            (n, Relation::Below, v)
        } else {
            return Err(DesignError::ConstraintNotRelation { text: text.into() }.into());
        };
        let value = value.trim_start_matches('=').trim();
        let bound: f64 = value
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| DesignError::ConstraintBound { text: text.into(), value: value.into() })?;
        Ok(Constraint { quantity: Quantity::parse(name.trim())?, relation, bound })
    }

    /// How far `value` is on the wrong side of the bound (0 when it holds; NaN breaks it).
    pub fn violation(&self, value: f64) -> f64 {
        if value.is_nan() {
            return f64::INFINITY;
        }
        match self.relation {
            Relation::Above if value > self.bound => 0.0,
            Relation::Below if value < self.bound => 0.0,
            _ => (value - self.bound).abs().max(f64::MIN_POSITIVE),
        }
    }

    pub fn describe(&self) -> String {
        let op = if self.relation == Relation::Above { '>' } else { '<' };
        format!("{} {op} {}", self.quantity.name(), crate::io::shortest(self.bound))
    }
}
