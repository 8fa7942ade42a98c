//! Segment frames in 3-D from the bones a Vicon Plug-in Gait model writes into a C3D file: for
//! each segment the origin `O` and three points `A`, `L`, `P` one segment length along its
//! anterior, lateral and proximal axes (labels `{L,R}FEO`, `{L,R}FEA`, ... for the femur; `TI`
//! tibia, `FO` foot, `PEL` pelvis). The points are low-pass filtered with their analytic
//! derivatives, and for each axis `e = d / |d|`, `d = X - O`:
//!
//! `e' = (d' - e r') / r`, `e'' = (d'' - 2 e' r' - e r'') / r`, with `r = |d|`, `r' = e . d'`,
//! `r'' = e' . d' + e . d''`.
//!
//! For any orthonormal triad (right- or left-handed: Plug-in Gait mirrors the right side)
//! `e_k' = w x e_k`, so the angular velocity and acceleration are
//!
//! `w = 1/2 sum_k e_k x e_k'`, `alpha = w' = 1/2 sum_k e_k x e_k''`.

use crate::biomech::error::{BiomechError, Result};
use crate::biomech::signal::{PassStart, lowpass_with_gaps};
use crate::biomech::vec3::{V3, add, cross, dot, scale, sub};

/// A point in lab axes at every sample: position, velocity, acceleration.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Track3 {
    pub p: Vec<V3>,
    pub v: Vec<V3>,
    pub a: Vec<V3>,
}

impl Track3 {
    /// Filter each coordinate of `pts` (NaN where missing) with the state-equation Butterworth
    /// filter, taking its own derivatives; gaps are filled after filtering.
    pub fn filtered(t: &[f64], pts: &[V3], cutoff_hz: f64, start: PassStart, name: &str) -> Result<Track3> {
        let mut out =
            Track3 { p: vec![[0.0; 3]; t.len()], v: vec![[0.0; 3]; t.len()], a: vec![[0.0; 3]; t.len()] };
        for k in 0..3 {
            let x: Vec<f64> = pts.iter().map(|q| q[k]).collect();
            let f = lowpass_with_gaps(t, &x, cutoff_hz, start).ok_or_else(|| BiomechError::EmptyChannel {
                path: name.into(),
                channel: "fewer than two finite samples".into(),
            })?;
            for i in 0..t.len() {
                out.p[i][k] = f.y[i];
                out.v[i][k] = f.dy[i];
                out.a[i][k] = f.ddy[i];
            }
        }
        Ok(out)
    }

    /// `(1 - w) a + w b`, sample by sample.
    pub fn between(a: &Track3, b: &Track3, w: f64) -> Track3 {
        let mix = |u: &[V3], v: &[V3]| u.iter().zip(v).map(|(u, v)| add(*u, scale(sub(*v, *u), w))).collect();
        Track3 { p: mix(&a.p, &b.p), v: mix(&a.v, &b.v), a: mix(&a.a, &b.a) }
    }
}

/// Axes in the order of the bone's points.
pub const AXES: [char; 3] = ['A', 'L', 'P'];

/// A segment's orientation at every sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SegmentFrames {
    /// Unit anterior, lateral and proximal axes in lab axes.
    pub axes: Vec<[V3; 3]>,
    /// Angular velocity \[rad/s\] and acceleration [rad/s^2] in lab axes.
    pub omega: Vec<V3>,
    pub alpha: Vec<V3>,
}

impl SegmentFrames {
    /// The frames of a bone from its filtered origin and axis points (`ends[k]` for the axis
    /// `AXES[k]`).
    pub fn of(origin: &Track3, ends: &[Track3; 3]) -> SegmentFrames {
        let n = origin.p.len();
        let mut f = SegmentFrames {
            axes: Vec::with_capacity(n),
            omega: Vec::with_capacity(n),
            alpha: Vec::with_capacity(n),
        };
        for i in 0..n {
            let mut axes = [[0.0; 3]; 3];
            let (mut w, mut al) = ([0.0; 3], [0.0; 3]);
            for (k, end) in ends.iter().enumerate() {
                let d = sub(end.p[i], origin.p[i]);
                let dv = sub(end.v[i], origin.v[i]);
                let da = sub(end.a[i], origin.a[i]);
                let r = dot(d, d).sqrt();
                let e = scale(d, 1.0 / r);
                let rv = dot(e, dv);
                let ev = scale(sub(dv, scale(e, rv)), 1.0 / r);
                let ra = dot(ev, dv) + dot(e, da);
                let ea = scale(sub(sub(da, scale(ev, 2.0 * rv)), scale(e, ra)), 1.0 / r);
                axes[k] = e;
                w = add(w, scale(cross(e, ev), 0.5));
                al = add(al, scale(cross(e, ea), 0.5));
            }
            f.axes.push(axes);
            f.omega.push(w);
            f.alpha.push(al);
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A frame spinning about a fixed tilted axis at a rate that grows linearly: the formulas
    /// give w and alpha exactly on the analytic derivatives of its points.
    #[test]
    fn a_frame_turning_about_a_fixed_axis_has_its_rate_and_acceleration() {
        let axis = crate::biomech::vec3::unit([0.3, -0.5, 0.8]);
        let (w0, dw) = (1.5, 0.7);
        let rot = |v: V3, th: f64| {
            // Rodrigues: v cos + (k x v) sin + k (k . v)(1 - cos)
            let (c, s) = (th.cos(), th.sin());
            add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1.0 - c)))
        };
        let base = [[0.0, 0.4, 0.0], [0.4, 0.0, 0.0], [0.0, 0.0, -0.4]]; // left-handed, as PiG's right side
        let o0 = [0.1, 0.2, 0.9];
        let ts = [0.0, 0.37, 1.1];
        let track = |pos: &dyn Fn(f64) -> V3| {
            // central differences of a smooth curve, step 1e-4: accurate to ~1e-8
            let h = 1e-4;
            let mut t3 = Track3::default();
            for &t in &ts {
                let (a, b, c) = (pos(t - h), pos(t), pos(t + h));
                t3.p.push(b);
                t3.v.push(scale(sub(c, a), 0.5 / h));
                t3.a.push(scale(add(sub(c, scale(b, 2.0)), a), 1.0 / (h * h)));
            }
            t3
        };
        let angle = |t: f64| w0 * t + 0.5 * dw * t * t;
        let origin = track(&|t| add(o0, [0.05 * t, 0.0, -0.02 * t * t]));
        let ends =
            base.map(|b| track(&|t: f64| add(add(o0, [0.05 * t, 0.0, -0.02 * t * t]), rot(b, angle(t)))));
        let f = SegmentFrames::of(&origin, &ends);
        for (i, &t) in ts.iter().enumerate() {
            let w = scale(axis, w0 + dw * t);
            let a = scale(axis, dw);
            for k in 0..3 {
                assert!((f.omega[i][k] - w[k]).abs() < 1e-6, "w {i}: {:?} vs {w:?}", f.omega[i]);
                assert!((f.alpha[i][k] - a[k]).abs() < 1e-4, "alpha {i}: {:?} vs {a:?}", f.alpha[i]);
            }
        }
    }
}
