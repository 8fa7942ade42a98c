//! Stochastic terrain: a slope change drawn for each step (Byl & Tedrake 2009, "Metastable
//! walking machines", Int. J. Robot. Res. 28(8):1040-1064, Sec. 3: the ground between one
//! foothold and the next is a ramp whose slope is drawn afresh at every step).
//!
//! The draws are counter-based: the value for step `k` of walker `j` is a pure function of
//! `(seed, j, k)` (SplitMix64's finaliser, Steele, Lea & Flood 2014, applied to the three keys
//! in turn), so a run is the same whatever the number of threads and whichever walkers are
//! run first. The Markov-chain method does not draw at all: it integrates over the
//! distribution with [`Nodes`].

use super::TerrainError;
use crate::error::Result;
use std::sync::Arc;

/// How the per-step slope change \[rad\] is distributed.
#[derive(Clone, Debug, PartialEq)]
pub enum Roughness {
    /// Normal with mean 0 and standard deviation `sd` (Byl & Tedrake's Gaussian terrain).
    Normal { sd: f64 },
    /// Uniform on `[-half_width, half_width]`.
    Uniform { half_width: f64 },
    /// Measured slope changes, drawn at random with replacement (their order is not kept).
    Samples(Arc<[f64]>),
}

/// Terrain for a run: the distribution and the seed of the draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    pub roughness: Roughness,
    pub seed: u64,
}

/// SplitMix64's output function (Steele, Lea & Flood 2014, "Fast splittable pseudorandom
/// number generators", OOPSLA).
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A uniform number in the open interval `(0, 1)` keyed by `(seed, walker, step)`.
pub fn uniform(seed: u64, walker: u64, step: u64) -> f64 {
    let h = mix(mix(mix(seed) ^ walker) ^ step);
    ((h >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// The complementary error function, `erfc(x)`, with fractional error below 1.2e-7 (the
/// Chebyshev fit of Press et al., "Numerical Recipes", 2nd ed., Sec. 6.2, `erfcc`).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

/// The standard normal distribution function `Phi(x) = erfc(-x / sqrt 2) / 2`.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// The standard normal quantile `Phi^-1(p)` for `p` in `(0, 1)`, relative error below
/// 1.15e-9 (P. J. Acklam's rational approximation, 2003).
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] =
        [7.784_695_709_041_462e-3, 3.224_671_290_700_398e-1, 2.445_134_137_142_996, 3.754_408_661_907_416];
    const LOW: f64 = 0.024_25;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < LOW {
        tail((-2.0 * p.ln()).sqrt())
    } else if p <= 1.0 - LOW {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    }
}

impl Roughness {
    /// Check the parameters: a finite, non-negative spread; at least one finite sample.
    pub fn validate(&self) -> Result<()> {
        let bad =
            |what, value| Err(TerrainError::OutOfRange { what, value, unit: " rad", range: "[0, 1]" }.into());
        match self {
            Roughness::Normal { sd } if !(sd.is_finite() && *sd >= 0.0 && *sd <= 1.0) => {
                bad("standard deviation", *sd)
            }
            Roughness::Uniform { half_width: h } if !(h.is_finite() && *h >= 0.0 && *h <= 1.0) => {
                bad("half-width", *h)
            }
            Roughness::Samples(v) if v.is_empty() => Err(TerrainError::NoSamples.into()),
            _ => Ok(()),
        }
    }

    /// The value at quantile `u` in `(0, 1)`.
    pub fn quantile(&self, u: f64) -> f64 {
        match self {
            Roughness::Normal { sd } => sd * normal_quantile(u),
            Roughness::Uniform { half_width } => half_width * (2.0 * u - 1.0),
            Roughness::Samples(v) => v[((u * v.len() as f64) as usize).min(v.len() - 1)],
        }
    }

    /// `P(lo <= delta < hi)`.
    pub fn mass(&self, lo: f64, hi: f64) -> f64 {
        match self {
            Roughness::Normal { sd } if *sd > 0.0 => {
                // the smaller tail of the two, for accuracy far out
                if lo >= 0.0 {
                    normal_cdf(-lo / sd) - normal_cdf(-hi / sd)
                } else {
                    normal_cdf(hi / sd) - normal_cdf(lo / sd)
                }
            }
            Roughness::Uniform { half_width: h } if *h > 0.0 => {
                let f = |x: f64| ((x + h) / (2.0 * h)).clamp(0.0, 1.0);
                f(hi) - f(lo)
            }
            Roughness::Samples(v) => v.iter().filter(|&&x| lo <= x && x < hi).count() as f64 / v.len() as f64,
            // no spread: all the mass at 0
            _ => f64::from(lo <= 0.0 && 0.0 < hi),
        }
    }

    /// The standard deviation of the slope change \[rad\].
    pub fn sd(&self) -> f64 {
        match self {
            Roughness::Normal { sd } => *sd,
            Roughness::Uniform { half_width } => half_width / 3f64.sqrt(),
            Roughness::Samples(v) => {
                let n = v.len() as f64;
                let mean = v.iter().sum::<f64>() / n;
                (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt()
            }
        }
    }

    /// The same shape with standard deviation `sd` (measured samples are scaled about 0).
    pub fn with_sd(&self, sd: f64) -> Roughness {
        match self {
            Roughness::Normal { .. } => Roughness::Normal { sd },
            Roughness::Uniform { .. } => Roughness::Uniform { half_width: sd * 3f64.sqrt() },
            Roughness::Samples(v) => {
                let k = if self.sd() > 0.0 { sd / self.sd() } else { 0.0 };
                Roughness::Samples(v.iter().map(|x| x * k).collect())
            }
        }
    }

    /// A short description, e.g. `normal, sd 0.01 rad`.
    pub fn describe(&self) -> String {
        match self {
            Roughness::Normal { sd } => format!("normal, sd {sd} rad"),
            Roughness::Uniform { half_width } => format!("uniform on [-{half_width}, {half_width}] rad"),
            Roughness::Samples(v) => format!("{} measured samples, sd {:.6} rad", v.len(), self.sd()),
        }
    }

    /// Slope changes from text: one number \[rad\] a line; blank lines and `#` comments skipped.
    pub fn parse_samples(text: &str) -> Result<Roughness> {
        let mut out = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            match line.parse::<f64>() {
                Ok(v) if v.is_finite() && v.abs() < 1.0 => out.push(v),
                _ => {
                    return Err(TerrainError::BadSample { line: i + 1, text: line.into() }.into());
                }
            }
        }
        let r = Roughness::Samples(out.into());
        r.validate()?;
        Ok(r)
    }
}

impl Terrain {
    /// The slope change \[rad\] met by walker `walker` at the start of its step `step`.
    pub fn slope_change(&self, walker: u64, step: u64) -> f64 {
        self.roughness.quantile(uniform(self.seed, walker, step))
    }
}

/// A quadrature of the distribution for the Markov chain: `values[k]` stands for the mass
/// between `edges[k]` and `edges[k + 1]` (the outer edges are infinite). The normal is cut into
/// equal bins over `span` standard deviations either side, the outer bins taking the tails,
/// so that the rare large slope changes behind the falls keep their probability; the uniform
/// into equal bins; measured samples are used as they are when there are few enough, else
/// binned over their range.
#[derive(Clone, Debug, PartialEq)]
pub struct Nodes {
    pub values: Vec<f64>,
    pub edges: Vec<f64>,
}

impl Nodes {
    pub fn new(r: &Roughness, count: usize, span: f64) -> Nodes {
        let count = count.max(1);
        let (lo, hi) = match r {
            Roughness::Normal { sd } => (-span * sd, span * sd),
            Roughness::Uniform { half_width } => (-half_width, *half_width),
            Roughness::Samples(v) => {
                let mut s: Vec<f64> = v.to_vec();
                s.sort_by(f64::total_cmp);
                s.dedup();
                if s.len() <= count {
                    let mut edges = vec![f64::NEG_INFINITY];
                    edges.extend(s.windows(2).map(|w| 0.5 * (w[0] + w[1])));
                    edges.push(f64::INFINITY);
                    return Nodes { values: s, edges };
                }
                (s[0], s[s.len() - 1])
            }
        };
        let width = (hi - lo) / count as f64;
        let values = (0..count).map(|k| lo + width * (k as f64 + 0.5)).collect();
        let mut edges: Vec<f64> = (0..=count).map(|k| lo + width * k as f64).collect();
        edges[0] = f64::NEG_INFINITY;
        edges[count] = f64::INFINITY;
        if width == 0.0 {
            return Nodes { values: vec![0.0], edges: vec![f64::NEG_INFINITY, f64::INFINITY] };
        }
        Nodes { values, edges }
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_keyed_not_sequential() {
        let t = Terrain { roughness: Roughness::Normal { sd: 0.01 }, seed: 7 };
        assert_eq!(t.slope_change(3, 10), t.slope_change(3, 10));
        assert_ne!(t.slope_change(3, 10), t.slope_change(4, 10));
        assert_ne!(t.slope_change(3, 10), t.slope_change(3, 11));
    }

    #[test]
    fn uniforms_have_the_moments_of_the_uniform_distribution() {
        let n = 200_000;
        let u: Vec<f64> = (0..n).map(|k| uniform(1, 0, k)).collect();
        let mean = u.iter().sum::<f64>() / n as f64;
        let var = u.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // standard errors: 1/sqrt(12 n) = 6.5e-4 for the mean, about 2e-4 for the variance
        assert!((mean - 0.5).abs() < 4e-3, "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 1.5e-3, "{var}");
    }

    #[test]
    fn quantile_inverts_the_cdf() {
        // Phi(1.959963984540054) = 0.975 (Abramowitz & Stegun, Table 26.5)
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 3e-9);
        for &p in &[1e-9, 1e-4, 0.02, 0.3, 0.5, 0.8, 0.99, 1.0 - 1e-7] {
            let x = normal_quantile(p);
            let back = normal_cdf(x);
            assert!(((back - p) / p.min(1.0 - p)).abs() < 3e-7, "p {p}: Phi(Phi^-1(p)) = {back}");
        }
    }

    #[test]
    fn node_masses_sum_to_one() {
        for r in [
            Roughness::Normal { sd: 0.02 },
            Roughness::Uniform { half_width: 0.03 },
            Roughness::Samples(vec![0.01, -0.02, 0.0, 0.03, 0.01].into()),
        ] {
            let n = Nodes::new(&r, 20, 5.0);
            let total: f64 = n.edges.windows(2).map(|e| r.mass(e[0], e[1])).sum();
            assert!((total - 1.0).abs() < 1e-6, "{r:?}: {total}");
            assert_eq!(n.edges.len(), n.values.len() + 1);
        }
    }
}
