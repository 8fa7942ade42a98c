//! The model: links, bodies, coordinates and phases of a legged walker, fixed once built.

use super::hip_control::HipControl;
use super::pairs::LinkPairs;

/// Most links a model has (stance shank and thigh, swing thigh and shank, torso, one spare).
pub const MAX_LINKS: usize = 6;
/// Most coordinates (angles) a model has: `N = 2 * n <= 8`.
pub const MAX_COORDS: usize = 4;
/// Most bodies (link masses and point masses).
pub const MAX_BODIES: usize = 8;

/// A point fixed to the mechanism: `C(th_root) + sum_k (a_k u_k + b_k p_k)`, one `(a, b)`
/// pair per link (zero for links not on the path from the stance foot to the point).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point {
    pub ab: [[f64; 2]; MAX_LINKS],
}

impl Point {
    /// Whether link `k` is on the path to this point (its `(a, b)` pair is not zero).
    #[inline]
    pub fn on(&self, k: usize) -> bool {
        let [a, b] = self.ab[k];
        a != 0.0 || b != 0.0
    }
    /// This point moved by `a u_k + b p_k`.
    pub fn plus(mut self, link: usize, a: f64, b: f64) -> Point {
        self.ab[link][0] += a;
        self.ab[link][1] += b;
        self
    }
    /// The vector from `other` to `self`, as a point relative to `other`.
    pub fn minus(&self, other: &Point) -> Point {
        Point {
            ab: std::array::from_fn(|k| [self.ab[k][0] - other.ab[k][0], self.ab[k][1] - other.ab[k][1]]),
        }
    }
}

/// A rigid link: its lower end (foot side) is its origin; it reaches `length` along `u`.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    pub name: String,
    /// Length [length unit], >= 0.
    pub length: f64,
    /// The lower end.
    pub origin: Point,
}

/// A mass: a link's own mass (with rotational inertia) or a point mass.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: String,
    /// Mass [mass unit], >= 0.
    pub mass: f64,
    /// Moment of inertia about the mass centre [mass length^2], >= 0.
    pub inertia: f64,
    /// The link it rotates with (`None` for a point mass).
    pub link: Option<usize>,
    /// Its mass centre.
    pub com: Point,
}

/// A phase of the step: which coordinate drives each link (links sharing one are locked).
#[derive(Clone, Debug, PartialEq)]
pub struct Phase {
    pub name: &'static str,
    pub coord_of: [usize; MAX_LINKS],
}

/// A torso held upright by a PD torque between the torso and the stance leg: the walker's
/// description of it, applied by its actuator (`control::TorsoPd` through the walker's force
/// port), not by the dynamics here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsoControl {
    pub torso: usize,
    /// The stance link at the hip, which takes the reaction torque.
    pub stance: usize,
    /// Proportional gain [torque/rad] and derivative gain [torque time/rad].
    pub kp: f64,
    pub kd: f64,
    /// Target torso angle from the vertical \[rad\], positive leaning forward.
    pub angle: f64,
}

/// Links of the knees of a kneed walker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Knees {
    pub stance_shank: usize,
    pub stance_thigh: usize,
    pub swing_thigh: usize,
    pub swing_shank: usize,
}

/// A planar legged walker as a tree of links rooted at the stance foot.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub links: Vec<Link>,
    pub bodies: Vec<Body>,
    /// Number of coordinates `n` (the state has `2 n` entries: angles, then rates).
    pub n: usize,
    /// The coordinate holding each link's angle.
    pub angle_of: [usize; MAX_LINKS],
    /// A link whose angle each coordinate is.
    pub rep: [usize; MAX_COORDS],
    pub phases: Vec<Phase>,
    /// Velocity map just after heel strike (knees locked through the impact), new labels.
    pub impact_coord_of: [usize; MAX_LINKS],
    /// At heel strike the legs swap: new link `k` is old link `swap[k]`.
    pub swap: [usize; MAX_LINKS],
    /// The stance foot's link, and the radius of both feet [length unit], >= 0.
    pub root: usize,
    pub radius: f64,
    /// Centre of the swing foot's arc (the foot point for point feet), and its link.
    pub swing_foot: Point,
    pub swing_foot_link: usize,
    pub hip: Point,
    /// Gravitational acceleration and slope \[rad\], positive downhill forward.
    pub gravity: f64,
    pub slope: f64,
    /// The torso link and its PD hold (the walker's actuator applies it).
    pub torso: Option<TorsoControl>,
    /// A hip torque law as the walker describes it (`None`: none); the walker's actuator
    /// applies it, the dynamics here are those of the passive mechanism.
    pub hip_control: Option<HipControl>,
    pub knees: Option<Knees>,
    /// Constant added to each link's coordinate to give its angle (the stance thigh sits at
    /// the knee stop's angle from its shank).
    pub angle_offset: [f64; MAX_LINKS],
    /// Hyperextension at the knee stop \[rad\], >= 0: a locked knee has
    /// `th_shank - th_thigh = -knee_stop`.
    pub knee_stop: f64,
    /// Derived: for each body, the links on the path to its mass centre (those with
    /// `com.on(k)`), in increasing order, and how many.
    pub body_links: [([usize; MAX_LINKS], usize); MAX_BODIES],
    /// Derived: for each link, the first link whose angle is the same coordinate plus the
    /// same offset (itself if none), so that its sine and cosine are computed once.
    pub same_angle: [usize; MAX_LINKS],
    /// Derived: the link-pair coefficients of the mass matrix and the bias.
    pub pairs: LinkPairs,
}

/// One leg segment, described from the hip down.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub name: String,
    pub length: f64,
    pub mass: f64,
    /// Mass centre below the segment's upper joint, along its axis.
    pub c: f64,
    /// Mass centre forward of the axis.
    pub w: f64,
    /// Inertia about the mass centre.
    pub inertia: f64,
}

/// A torso on the hip.
#[derive(Clone, Debug, PartialEq)]
pub struct TorsoSpec {
    pub length: f64,
    pub mass: f64,
    /// Mass centre above the hip, along the torso, and forward of its axis.
    pub c: f64,
    pub w: f64,
    pub inertia: f64,
    pub kp: f64,
    pub kd: f64,
    pub angle: f64,
}

/// What a legged walker is made of: the model is built from this for both legs.
#[derive(Clone, Debug, PartialEq)]
pub struct LeggedSpec {
    pub hip_mass: f64,
    /// One or two segments (leg, or thigh and shank), from the hip down.
    pub segments: Vec<Segment>,
    pub foot_radius: f64,
    /// Arc centre above the lowest segment's lower end, and forward of its axis.
    pub foot_centre: [f64; 2],
    pub torso: Option<TorsoSpec>,
    /// Hyperextension angle of the knee stop \[rad\] (0: the knee locks straight).
    pub knee_stop: f64,
    pub gravity: f64,
    pub slope: f64,
}

const STRAIGHT_PHASES: [&str; 1] = ["stance"];
const KNEED_PHASES: [&str; 2] = ["knee free", "knee locked"];

impl Model {
    /// Build both legs (and the torso) from a one-leg description.
    ///
    /// Links, straight legs: `0` stance leg, `1` swing leg; kneed: `0` stance shank,
    /// `1` stance thigh, `2` swing thigh, `3` swing shank; the torso comes last.
    /// Coordinates: stance leg (its knee stays locked), swing thigh, swing shank, torso.
    pub fn legged(spec: &LeggedSpec) -> Model {
        let kneed = spec.segments.len() == 2;
        let segs: Vec<&Segment> = spec.segments.iter().collect();
        // stance chain from the foot up: the lowest segment first
        let stance_order: Vec<usize> = (0..segs.len()).rev().collect();
        let mut links = Vec::new();
        let mut bodies = Vec::new();
        let [fa, fb] = spec.foot_centre;
        let mut origin = Point::default();
        for (i, &s) in stance_order.iter().enumerate() {
            let k = links.len();
            if i == 0 {
                origin = origin.plus(k, -fa, -fb);
            }
            links.push(Link { name: format!("stance {}", segs[s].name), length: segs[s].length, origin });
            bodies.push(Body {
                name: format!("stance {}", segs[s].name),
                mass: segs[s].mass,
                inertia: segs[s].inertia,
                link: Some(k),
                com: origin.plus(k, segs[s].length - segs[s].c, segs[s].w),
            });
            origin = origin.plus(k, segs[s].length, 0.0);
        }
        let hip = origin;
        let stance_hip_link = links.len() - 1;
        let mut top = hip;
        for (s, seg) in segs.iter().enumerate() {
            let k = links.len();
            let o = top.plus(k, -seg.length, 0.0);
            links.push(Link { name: format!("swing {}", seg.name), length: seg.length, origin: o });
            bodies.push(Body {
                name: format!("swing {}", seg.name),
                mass: seg.mass,
                inertia: seg.inertia,
                link: Some(k),
                com: o.plus(k, seg.length - seg.c, seg.w),
            });
            top = o;
            let _ = s;
        }
        let swing_foot_link = links.len() - 1;
        let swing_foot = top.plus(swing_foot_link, fa, fb);
        bodies.push(Body { name: "hip".into(), mass: spec.hip_mass, inertia: 0.0, link: None, com: hip });
        let nlegs = links.len();
        let mut torso = None;
        if let Some(t) = &spec.torso {
            let k = links.len();
            links.push(Link { name: "torso".into(), length: t.length, origin: hip });
            bodies.push(Body {
                name: "torso".into(),
                mass: t.mass,
                inertia: t.inertia,
                link: Some(k),
                com: hip.plus(k, t.c, t.w),
            });
            torso =
                Some(TorsoControl { torso: k, stance: stance_hip_link, kp: t.kp, kd: t.kd, angle: t.angle });
        }
        let mut angle_of = [0usize; MAX_LINKS];
        let mut rep = [0usize; MAX_COORDS];
        let mut swap: [usize; MAX_LINKS] = std::array::from_fn(|k| k);
        let (phases, impact_coord_of, knees, n);
        if kneed {
            angle_of[..4].copy_from_slice(&[0, 0, 1, 2]);
            rep[..3].copy_from_slice(&[0, 2, 3]);
            swap[..4].copy_from_slice(&[3, 2, 1, 0]);
            let mut locked = angle_of;
            locked[3] = 1;
            n = 3;
            if let Some(t) = &torso {
                angle_of[t.torso] = 3;
                locked[t.torso] = 3;
                rep[3] = t.torso;
            }
            phases = vec![
                Phase { name: KNEED_PHASES[0], coord_of: angle_of },
                Phase { name: KNEED_PHASES[1], coord_of: locked },
            ];
            impact_coord_of = locked;
            knees = Some(Knees { stance_shank: 0, stance_thigh: 1, swing_thigh: 2, swing_shank: 3 });
        } else {
            angle_of[..2].copy_from_slice(&[0, 1]);
            rep[..2].copy_from_slice(&[0, 1]);
            swap[..2].copy_from_slice(&[1, 0]);
            n = 2;
            if let Some(t) = &torso {
                angle_of[t.torso] = 2;
                rep[2] = t.torso;
            }
            phases = vec![Phase { name: STRAIGHT_PHASES[0], coord_of: angle_of }];
            impact_coord_of = angle_of;
            knees = None;
        }
        let n = n + usize::from(torso.is_some());
        let mut angle_offset = [0.0; MAX_LINKS];
        let knee_stop = if kneed { spec.knee_stop } else { 0.0 };
        if kneed {
            angle_offset[1] = knee_stop; // th_thigh = th_shank + stop
        }
        debug_assert!(nlegs <= 4);
        let mut model = Model {
            body_links: [([0usize; MAX_LINKS], 0usize); MAX_BODIES],
            same_angle: [0; MAX_LINKS],
            pairs: LinkPairs::default(),
            links,
            bodies,
            n,
            angle_of,
            rep,
            phases,
            impact_coord_of,
            swap,
            root: 0,
            radius: spec.foot_radius,
            swing_foot,
            swing_foot_link,
            hip,
            gravity: spec.gravity,
            slope: spec.slope,
            torso,
            hip_control: None,
            knees,
            angle_offset,
            knee_stop,
        };
        model.update_derived();
        model
    }

    /// Recompute the derived fields (`body_links`, `same_angle`, `pairs`) from the others:
    /// call it after changing links, bodies, coordinates, phases, radius or slope.
    pub fn update_derived(&mut self) {
        let (angle_of, angle_offset) = (&self.angle_of, &self.angle_offset);
        self.body_links = [([0usize; MAX_LINKS], 0usize); MAX_BODIES];
        for (i, b) in self.bodies.iter().enumerate() {
            for k in 0..self.links.len() {
                if b.com.on(k) {
                    let (list, len) = &mut self.body_links[i];
                    list[*len] = k;
                    *len += 1;
                }
            }
        }
        self.same_angle = std::array::from_fn(|k| {
            (0..k)
                .find(|&j| {
                    angle_of[j] == angle_of[k] && angle_offset[j].to_bits() == angle_offset[k].to_bits()
                })
                .unwrap_or(k)
        });
        self.pairs = LinkPairs::new(self);
    }

    /// The links on the path to body `i`'s mass centre, in increasing order.
    #[inline]
    pub fn links_of_body(&self, i: usize) -> &[usize] {
        let (list, len) = &self.body_links[i];
        &list[..*len]
    }

    /// Number of links.
    pub fn nl(&self) -> usize {
        self.links.len()
    }

    /// Whether coordinate `c` is free in `phase` (else it follows the coordinate of its link).
    pub fn is_free(&self, phase: usize, c: usize) -> bool {
        self.phases[phase].coord_of[self.rep[c]] == c
    }

    /// The coordinate whose rate coordinate `c` takes in `phase`.
    pub fn master(&self, phase: usize, c: usize) -> usize {
        self.phases[phase].coord_of[self.rep[c]]
    }

    /// Total mass.
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// Distance from the stance foot's arc centre to the hip with the leg straight.
    pub fn leg_length(&self) -> f64 {
        let mut s = [0.0f64; 2];
        for k in 0..self.nl() {
            s[0] += self.hip.ab[k][0];
            s[1] += self.hip.ab[k][1];
        }
        (s[0] * s[0] + s[1] * s[1]).sqrt() + self.radius
    }
}
