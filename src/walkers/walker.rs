//! What a walker adds to a hybrid system: named state, units, geometry, and gait guesses.

use super::params::Params;
use crate::error::Result;
use crate::hybrid::HybridModel;
use crate::real::Real;
use nalgebra::Complex;

/// Units a walker speaks in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Units {
    pub length: &'static str,
    pub time: &'static str,
    pub mass: &'static str,
    pub energy: &'static str,
}

/// SI units.
pub const SI: Units = Units { length: "m", time: "s", mass: "kg", energy: "J" };
/// Scaled by leg length `l`, gravity `g` and total (or hip) mass `M`.
pub const SCALED: Units = Units { length: "l", time: "sqrt(l/g)", mass: "M", energy: "M g l" };

/// A point of the walker's stick figure, in the world frame (x forward, y up), with the
/// stance foot's contact point at the origin; `Joint<3>` is a point of a 3-D figure
/// ([`Walker::pose_3d`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint<const D: usize = 2> {
    pub name: &'static str,
    pub at: [f64; D],
}

/// A 3-D stick figure: its joints and the links between them (indices into the joints).
pub type Pose3 = (Vec<Joint<3>>, &'static [(usize, usize)]);

/// A walker: a hybrid system whose step ends at heel strike, with names and geometry.
pub trait Walker<const N: usize>: HybridModel<N> + Clone + Send {
    /// Registry name, e.g. `simplest`.
    fn name(&self) -> &'static str;
    /// The same walker with one parameter changed (checked against its range).
    fn with_param(&self, name: &str, value: f64) -> Result<Self>;
    fn params(&self) -> &Params;
    fn units(&self) -> Units;
    fn state_names(&self) -> [&'static str; N];
    /// Unit of each state variable.
    fn state_units(&self) -> [&'static str; N];
    /// The state variable that is the rate of variable `i`, for phase portraits: by default
    /// the one named `{name}_dot`.
    fn rate_of(&self, i: usize) -> Option<usize> {
        let names = self.state_names();
        names.iter().position(|n| *n == format!("{}_dot", names[i]))
    }
    /// What the state's angles are measured from and which way is positive, for `ambler show`.
    fn sign_convention(&self) -> &'static str {
        ""
    }
    /// The ground slope \[rad\], positive downhill in the direction of walking.
    fn slope(&self) -> f64;
    /// Total weight `m g` of the walker, for the cost of transport.
    fn weight(&self) -> f64;
    /// Distance between the feet along the slope at heel strike, from the pre-impact state.
    fn step_length(&self, pre: &[f64; N]) -> f64;
    /// Start-of-step guesses from which Newton's method finds the gaits.
    fn gait_seeds(&self) -> Vec<[f64; N]>;
    /// A step that lasts longer than this has missed its heel strike.
    fn step_time_limit(&self) -> f64;
    /// Point masses `(mass, position)` in the world frame with the stance contact point at the
    /// origin; generic so that velocities come from dual numbers.
    fn mass_points<D: Real>(&self, x: &[D; N]) -> Vec<(f64, [D; 2])>;
    /// Gravitational acceleration in the walker's units.
    fn gravity(&self) -> f64;
    /// Stick-figure joints for drawing, and the links between them (indices into the joints).
    fn pose(&self, x: &[f64; N]) -> (Vec<Joint>, &'static [(usize, usize)]);
    /// The stick figure in three dimensions, for a walker that leaves the sagittal plane;
    /// `None` (the default) for a planar walker. Joints are in the slope frame (`x` down the
    /// fall line, `y` along the slope's outward normal, `z` lateral) with the stance foot at
    /// the origin, and described as the walker's state is: reflected at every heel strike so
    /// that the swing leg is always on the `+z` side (the world picture mirrors odd steps back,
    /// [`crate::plots::Timeline3d`]). The joint named `swing foot` is where the next stance
    /// foot lands, and `stance hip` and `swing hip` are the ends of the hip axle.
    fn pose_3d(&self, _x: &[f64; N]) -> Option<Pose3> {
        None
    }
    /// Whether `ambler report` follows the gaits in the slope (a continuation of some hundred
    /// Newton solves with the stride's Jacobian); `false` for a walker whose stride is so dear
    /// that the sweep would take many minutes, for which the report names the `sweep` command.
    fn report_slope_sweep(&self) -> bool {
        true
    }
    /// Work done by impulses applied at the transition, from the pre-impact state: a toe-off
    /// push-off just before the heel-strike collision, a kick just after it; 0 for a passive
    /// walker. The collision loss is what the transition takes out beyond this.
    fn impulse_work(&self, _pre: &[f64; N]) -> f64 {
        0.0
    }
    /// Work done by actuator torques during the step from `start` to `pre`, for the actuators
    /// whose work has a closed form (a constant torque, a potential force, an energy
    /// constraint); 0 for a passive walker. The others report their power instead
    /// ([`HybridModel::actuator_power`]) and the step integrates it.
    fn swing_work(&self, _start: &[f64; N], _pre: &[f64; N]) -> f64 {
        0.0
    }
    /// The event that ends a stride, where the Poincaré section lies: a walker's heel strike,
    /// a runner's apex. Outputs name the start-of-step state after it.
    fn section(&self) -> &'static str {
        "heel strike"
    }
    /// Whether the walker keeps its energy through the whole stride, the section included (a
    /// runner on springs), so that it needs no slope or actuator to keep going.
    fn conservative(&self) -> bool {
        false
    }
    /// Radius of the feet (0 for point feet).
    fn foot_radius(&self) -> f64 {
        0.0
    }
    /// Complete a start-of-step state where the impact relations fix some variables from
    /// others: variables marked `given` are kept, the rest may be overwritten. Used to build
    /// start states on a 2-D slice (basins of attraction). The default changes nothing.
    fn complete_on_section(&self, _x: &mut [f64; N], _given: &[bool; N]) {}
    /// The same physical state described against ground turned by `by` \[rad\] (the slope
    /// made steeper downhill by `by`): what a per-step slope change does to the start of the
    /// next step on rough terrain. Angles measured from the slope normal grow by `by`; angles
    /// from the vertical and between links do not change. The default is for walkers whose
    /// angles are all from the vertical or relative (the slope enters only their guards).
    fn turn_ground(&self, x: &[f64; N], _by: f64) -> [f64; N] {
        *x
    }
    /// Names with units (`name [unit]`) of extra quantities along the motion, such as the
    /// ground reaction force and the validity margins; none unless the walker provides them.
    fn sample_columns(&self) -> Vec<String> {
        Vec::new()
    }
    /// Values of [`Walker::sample_columns`] at `x` in `mode`.
    fn sample_values(&self, _mode: usize, _x: &[f64; N]) -> Vec<f64> {
        Vec::new()
    }
    /// Names with units of extra quantities of each heel strike (impulses, lift-off).
    fn impact_columns(&self) -> Vec<String> {
        Vec::new()
    }
    /// Values of [`Walker::impact_columns`] from the state just before heel strike.
    fn impact_values(&self, _mode: usize, _pre: &[f64; N]) -> Vec<f64> {
        Vec::new()
    }
    /// Whether the impulses of the heel strike from `pre` are physical: the push-off pushes on
    /// the ground and the heel-strike impulse compresses the leading leg (McGeer 1991, Sec. 4:
    /// otherwise "the heel strike impulse then becomes a non-physical downward pull"); `None`
    /// when the walker does not check.
    fn impact_admissible(&self, _pre: &[f64; N]) -> Option<bool> {
        None
    }
    /// Names for the eigenvalues of a gait's stride Jacobian (McGeer's speed, swing and
    /// totter modes), given each eigenvalue with its eigenvector, largest first; empty when
    /// the walker names none.
    fn eigen_names(&self, _modes: &[(Complex<f64>, &[Complex<f64>])]) -> Vec<String> {
        Vec::new()
    }
    /// Names for the gaits in order of increasing step period (McGeer's and Garcia's
    /// short- and long-period gaits).
    fn gait_names(&self, count: usize) -> Vec<String> {
        match count {
            1 => vec![crate::gait::ONLY_GAIT.into()],
            2 => vec!["short-period".into(), "long-period".into()],
            n => (1..=n).map(|i| format!("gait-{i}")).collect(),
        }
    }
}

/// The [`Walker`] methods of a walker that is built from its parameter set alone: its registry
/// name, its units, its `params` field, and a parameter change as a rebuild through
/// `Self::new(params)`, so that every check of `new` runs again on the changed set. Used
/// inside `impl Walker<N> for ...`, where `Params`, `Units` and `Result` are in scope.
macro_rules! walker_from_params {
    ($name:literal, $units:expr) => {
        fn name(&self) -> &'static str {
            $name
        }
        fn with_param(&self, name: &str, value: f64) -> Result<Self> {
            let mut p = self.params.clone();
            p.set(name, value)?;
            Self::new(p)
        }
        fn params(&self) -> &Params {
            &self.params
        }
        fn units(&self) -> Units {
            $units
        }
    };
}
pub(crate) use walker_from_params;
