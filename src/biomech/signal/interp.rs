//! Linear interpolation on increasing sample times.

/// Values of the samples `(ts, vs)` at each time of `at`, linearly interpolated; the first
/// and last sample are held outside `ts`.
pub fn linear_at(ts: &[f64], vs: &[f64], at: &[f64]) -> Vec<f64> {
    debug_assert_eq!(ts.len(), vs.len());
    let n = ts.len();
    let mut out = Vec::with_capacity(at.len());
    let mut k = 0;
    for &t in at {
        if n == 0 {
            out.push(f64::NAN);
            continue;
        }
        if t <= ts[0] {
            out.push(vs[0]);
            continue;
        }
        if t >= ts[n - 1] {
            out.push(vs[n - 1]);
            continue;
        }
        if ts[k] > t {
            k = 0;
        }
        while ts[k + 1] < t {
            k += 1;
        }
        let w = (t - ts[k]) / (ts[k + 1] - ts[k]);
        out.push(vs[k] + w * (vs[k + 1] - vs[k]));
    }
    out
}
