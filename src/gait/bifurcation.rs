//! Bifurcations of cycles along a branch (Kuznetsov 2004, Sec. 10.2): test functions that
//! change sign where a multiplier of `DP^k` crosses the unit circle, their location by
//! regula falsi with corrector solves, and the switch to the period-doubled branch.
//!
//! - fold: `det(DP^k - I)`, a real multiplier through +1 (and the branch turns in `u`);
//! - period doubling: `det(DP^k + I)`, a real multiplier through -1;
//! - Neimark-Sacker: `prod_{i<j} (mu_i mu_j - 1)`, the bialternate product, with a complex pair
//!   on the unit circle at the zero (a real pair with `mu_i mu_j = 1` is a neutral saddle, not
//!   a bifurcation, and is skipped).

use super::corrector::{Node, Problem};
use crate::walkers::Walker;
use nalgebra::{Complex, DMatrix};
use serde::Serialize;

/// What happened at a bifurcation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Fold,
    PeriodDoubling,
    NeimarkSacker,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Fold => "fold",
            Kind::PeriodDoubling => "period-doubling",
            Kind::NeimarkSacker => "neimark-sacker",
        }
    }
}

/// A located bifurcation.
#[derive(Clone, Debug)]
pub struct Bifurcation<const N: usize> {
    pub kind: Kind,
    /// Parameter value.
    pub value: f64,
    /// Index of the branch it lies on.
    pub branch: usize,
    pub period_multiple: usize,
    pub state: [f64; N],
    pub eigenvalues: Vec<Complex<f64>>,
    /// Width of the final bracket in the parameter.
    pub accuracy: f64,
}

/// The three test functions at one point.
#[derive(Clone, Copy, Debug)]
pub struct TestValues {
    pub fold: f64,
    pub period_doubling: f64,
    pub neimark_sacker: f64,
}

impl TestValues {
    fn get(&self, kind: Kind) -> f64 {
        match kind {
            Kind::Fold => self.fold,
            Kind::PeriodDoubling => self.period_doubling,
            Kind::NeimarkSacker => self.neimark_sacker,
        }
    }
}

/// Test functions from the Jacobian and its multipliers.
pub fn test_values<const N: usize>(jac: &[[f64; N]; N], mu: &[Complex<f64>]) -> TestValues {
    let shifted =
        |s: f64| DMatrix::<f64>::from_fn(N, N, |i, j| jac[i][j] + if i == j { s } else { 0.0 }).determinant();
    let mut ns = Complex::new(1.0, 0.0);
    for i in 0..mu.len() {
        for j in i + 1..mu.len() {
            ns *= mu[i] * mu[j] - 1.0;
        }
    }
    TestValues { fold: shifted(-1.0), period_doubling: shifted(1.0), neimark_sacker: ns.re }
}

/// Multipliers this close to their critical value confirm a located bifurcation.
const CONFIRM: f64 = 1e-4;

/// Sign changes of the test functions between `a` and `b`, each located and confirmed, with
/// the node at the bifurcation.
pub(crate) fn detect<W: Walker<N>, const N: usize>(
    pb: &Problem<'_, W, N>,
    a: &Node<N>,
    b: &Node<N>,
    k: usize,
    branch: usize,
) -> Vec<(Bifurcation<N>, Node<N>)> {
    let mut out = Vec::new();
    for kind in [Kind::Fold, Kind::PeriodDoubling, Kind::NeimarkSacker] {
        let (ga, gb) = (a.tests.get(kind), b.tests.get(kind));
        if ga == 0.0 || ga.signum() == gb.signum() {
            continue;
        }
        if kind == Kind::Fold && a.tangent[N] * b.tangent[N] > 0.0 {
            // det(DP - I) changed sign but the branch did not turn: a branch point.
            continue;
        }
        let Some((node, accuracy)) = locate(pb, a, b, k, kind) else {
            continue;
        };
        let mu = &node.point.eigenvalues;
        let confirmed = match kind {
            Kind::Fold => true,
            Kind::PeriodDoubling => mu.iter().any(|m| (m.re + 1.0).abs() < CONFIRM && m.im.abs() < CONFIRM),
            Kind::NeimarkSacker => mu.iter().any(|m| (m.norm() - 1.0).abs() < CONFIRM && m.im.abs() > 1e-6),
        };
        if !confirmed {
            continue;
        }
        out.push((
            Bifurcation {
                kind,
                value: node.point.value,
                branch,
                period_multiple: k,
                state: node.point.state,
                eigenvalues: mu.clone(),
                accuracy,
            },
            node,
        ));
    }
    out.sort_by(|p, q| {
        let d = |n: &Node<N>| (0..=N).map(|i| (n.y[i] - a.y[i]).abs()).sum::<f64>();
        d(&p.1).total_cmp(&d(&q.1))
    });
    out
}

/// Regula falsi (Illinois) along the arclength from `a` towards `b` on the test function of
/// `kind`, each trial point corrected onto the branch; stops when the bracket is narrower than
/// the options' `locate_tol` in the parameter.
fn locate<W: Walker<N>, const N: usize>(
    pb: &Problem<'_, W, N>,
    a: &Node<N>,
    b: &Node<N>,
    k: usize,
    kind: Kind,
) -> Option<(Node<N>, f64)> {
    let t = &a.tangent;
    let sb: f64 = (0..=N).map(|i| t[i] * (b.y[i] - a.y[i])).sum();
    let (mut s_lo, mut g_lo, mut v_lo) = (0.0, a.tests.get(kind), a.point.value);
    let (mut s_hi, mut g_hi, mut v_hi) = (sb, b.tests.get(kind), b.point.value);
    let mut best = if g_lo.abs() < g_hi.abs() { a.clone() } else { b.clone() };
    let mut side = 0i8;
    for _ in 0..80 {
        let width = (v_hi - v_lo).abs();
        if width < pb.opts.locate_tol || (s_hi - s_lo).abs() < 1e-15 {
            return Some((best, width));
        }
        let mut s = (s_lo * g_hi - s_hi * g_lo) / (g_hi - g_lo);
        if !(s.is_finite() && (s - s_lo) * (s - s_hi) < 0.0) {
            s = 0.5 * (s_lo + s_hi);
        }
        let pred: Vec<f64> = (0..=N).map(|i| a.y[i] + s * t[i]).collect();
        let (y, e) = pb.correct(&pred, k, t, &a.y, s).ok()?;
        let node = pb.node(y, &e, t)?;
        let g = node.tests.get(kind);
        let v = node.point.value;
        best = node;
        if g == 0.0 {
            return Some((best, 0.0));
        }
        if g.signum() == g_lo.signum() {
            (s_lo, g_lo, v_lo) = (s, g, v);
            if side == -1 {
                g_hi *= 0.5;
            }
            side = -1;
        } else {
            (s_hi, g_hi, v_hi) = (s, g, v);
            if side == 1 {
                g_lo *= 0.5;
            }
            side = 1;
        }
    }
    Some((best, (v_hi - v_lo).abs()))
}

/// At a period doubling of a period-`k` branch, a point of the period-`2k` branch: a fixed
/// point of `P^(2k)` a small distance from the bifurcation along the eigenvector `v` of the
/// multiplier -1 (the new branch leaves the old one in that direction; Seydel 2010, Sec. 7.6).
pub(crate) fn switch_period_doubling<W: Walker<N>, const N: usize>(
    pb: &Problem<'_, W, N>,
    at: &Node<N>,
    k: usize,
) -> Option<Node<N>> {
    let modes = super::eigen::modes(&at.jac).ok()?;
    let m = modes.iter().min_by(|p, q| (p.value + 1.0).norm().total_cmp(&(q.value + 1.0).norm()))?;
    let mut v: Vec<f64> = m.vector.iter().map(|c| c.re).collect();
    let norm = v.iter().map(|c| c * c).sum::<f64>().sqrt();
    if norm == 0.0 {
        return None;
    }
    v.iter_mut().for_each(|c| *c /= norm);
    v.push(0.0);
    for eps in [1e-3, 3e-4, 3e-3, 1e-4] {
        let guess: Vec<f64> = (0..=N).map(|i| at.y[i] + eps * v[i]).collect();
        let Ok((y, e)) = pb.correct(&guess, 2 * k, &v, &at.y, eps) else {
            continue;
        };
        // A genuine period-2k cycle, not the period-k one it came from.
        let x: [f64; N] = std::array::from_fn(|i| y[i]);
        let Ok(ek) = pb.eval(&x, y[N], k) else {
            continue;
        };
        let r = ek.f.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        if r > 0.1 * eps
            && let Some(node) = pb.node(y, &e, &v)
        {
            return Some(node);
        }
    }
    None
}
