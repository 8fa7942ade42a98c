//! The catalogue of walkers.

mod compass;
mod compass_pushoff;
mod expr;
mod files;
pub mod flight;
mod geometry;
mod input;
mod inverted_pendulum;
pub mod mcgeer3d;
pub mod mcgeer3d_roll;
mod mcgeer_run;
mod mech_walker;
mod params;
mod reaction;
mod rimless;
mod simplest;
pub mod simplest_pump;
mod simplest_pumped;
mod slip_run;
mod slip_walk;
mod spring_leg;
mod walker;
mod walker_file;

pub use compass::{CompassDrive, CompassGait, CompassPlant};
pub use expr::eval as eval_expression;
pub use files::{FILE_MODELS, file_model_info, load_file};
pub use geometry::slope_to_world;
pub use input::{ForceInput, ImpulseInput, Impulses, MAX_IMPULSES, SeedHint};
pub use inverted_pendulum::InvertedPendulumWalker;
pub use mcgeer_run::{McGeerRunner, RunnerBody};
pub use mcgeer3d::McGeer3d;
pub use mcgeer3d_roll::McGeer3dRoll;
pub use mech_walker::{FileDrive, MechPlant, MechWalker};
pub use params::{ParamKind, ParamSpec, Params};
pub use reaction::{ground_reaction, slope_components};
pub use rimless::RimlessWheel;
pub use simplest::{
    GARCIA_LONG_0009, GARCIA_SHORT_0009, ImpactMargins, SimplestDrive, SimplestPlant, SimplestWalker,
};
pub use simplest_pumped::SimplestPumped;
pub use slip_run::SlipRunner;
pub use slip_walk::SlipWalker;
pub use spring_leg::SpringLeg;
pub use walker::{Joint, Pose3, SCALED, SI, Units, Walker};
pub use walker_file::{HipLaw, Validity, WalkerFile};

use crate::error::{AmblerError, Result};

/// A built-in model: its name, what it is, where it comes from.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    pub name: &'static str,
    pub title: &'static str,
    pub source: &'static str,
    pub units: &'static str,
    pub specs: &'static [ParamSpec],
}

/// Every built-in model.
pub const MODELS: &[ModelInfo] = &[
    ModelInfo {
        name: "rimless",
        title: "rimless wheel: a hub mass on n massless spokes",
        source: "McGeer 1990, Int. J. Robot. Res. 9(2); Coleman, Chatterjee & Ruina 1997",
        units: "scaled by leg length l, gravity g and mass M",
        specs: rimless::SPECS,
    },
    ModelInfo {
        name: "simplest",
        title: "simplest walker: hip mass, massless legs, infinitesimal feet",
        source: "Garcia, Chatterjee, Ruina & Coleman 1998, J. Biomech. Eng. 120:281-288",
        units: "scaled by leg length l, gravity g and hip mass M",
        specs: simplest::SPECS,
    },
    ModelInfo {
        name: "compass",
        title: "compass gait: two legs with point masses and a hip mass",
        source: "Goswami, Thuilot & Espiau 1998, Int. J. Robot. Res. 17(12):1282-1301",
        units: "SI",
        specs: compass::SPECS,
    },
    ModelInfo {
        name: "compass-hussain",
        title: "compass gait with the parameters of Hussain et al. (Table 1)",
        source: "Hussain et al., 'Dynamic modeling and numerical simulations of a passive robotic walker using Euler-Lagrange method', Table 1",
        units: "SI",
        specs: compass::SPECS_HUSSAIN,
    },
    ModelInfo {
        name: "slip-run",
        title: "spring-mass running: a point mass bouncing on a massless spring leg",
        source: "Seyfarth, Geyer, Guenther & Blickhan 2002, J. Biomech. 35:649-655",
        units: "SI",
        specs: slip_run::SPECS,
    },
    ModelInfo {
        name: "slip-walk",
        title: "spring-mass walking: a point mass on two massless spring legs, with double support",
        source: "Geyer, Seyfarth & Blickhan 2006, Proc. R. Soc. B 273:2861-2867",
        units: "SI",
        specs: slip_walk::SPECS,
    },
    ModelInfo {
        name: "inverted-pendulum",
        title: "inverted-pendulum walking: a point mass vaulting over rigid massless legs",
        source: "seed 001 Sec. 2; Kuo, Donelan & Ruina 2005, Exerc. Sport Sci. Rev. 33(2):88-97",
        units: "scaled by leg length l, gravity g and mass M",
        specs: inverted_pendulum::SPECS,
    },
    ModelInfo {
        name: "mcgeer-3d",
        title: "McGeer's 3-D biped: straight legs on a hip axle of width w_hip, free to yaw, roll and pitch",
        source: "McGeer 1991, 'Passive dynamic biped catalogue', Sec. 3, Fig. 12",
        units: "scaled by leg length l, gravity g and total mass M",
        specs: mcgeer3d::SPECS,
    },
    ModelInfo {
        name: "mcgeer-3d-roll",
        title: "McGeer's 3-D biped with roll-spring hips: each leg also rolls about its fore/aft axis on a torsional spring",
        source: "McGeer 1991, 'Passive dynamic biped catalogue', Sec. 3 (end: roll joints with stiff torsional springs)",
        units: "scaled by leg length l, gravity g and total mass M",
        specs: mcgeer3d_roll::SPECS,
    },
    ModelInfo {
        name: "mcgeer-run",
        title: "McGeer's passive runner: two telescopic spring legs with mass on a hip spring",
        source: "McGeer 1989, 'Passive bipedal running', Proc. R. Soc. Lond. B 240:107-134; McGeer 1991, 'Passive dynamic biped catalogue', Fig. 6",
        units: "SI",
        specs: mcgeer_run::SPECS,
    },
    ModelInfo {
        name: "mcgeer-hop",
        title: "McGeer's passive hopper: one spring leg bouncing, the other scissoring on the hip spring",
        source: "McGeer 1989, 'Passive bipedal running', Proc. R. Soc. Lond. B 240:107-134; McGeer 1991, 'Passive dynamic biped catalogue', Fig. 7",
        units: "SI",
        specs: mcgeer_run::SPECS,
    },
    ModelInfo {
        name: "simplest-pump",
        title: "simplest walker with telescoping legs pumping their length with their angle",
        source: "McGeer 1991, 'Passive dynamic biped catalogue', Sec. 4, eq. 15, on Garcia et al. 1998",
        units: "scaled by leg length l, gravity g and hip mass M",
        specs: simplest_pumped::SPECS,
    },
];

/// The model called `name`, or an error that lists the known ones.
pub fn model_info(name: &str) -> Result<&'static ModelInfo> {
    if let Some(m) = MODELS.iter().find(|m| m.name == name) {
        return Ok(m);
    }
    file_model_info(name)?.ok_or_else(|| AmblerError::UnknownModel {
        name: name.into(),
        known: MODELS
            .iter()
            .map(|m| m.name)
            .chain(FILE_MODELS.iter().map(|(n, _)| *n))
            .collect::<Vec<_>>()
            .join(", ")
            + " (or the path of a walker file, NAME.toml)",
    })
}

/// A built walker of any built-in kind.
#[derive(Clone, Debug)]
pub enum AnyWalker {
    Rimless(RimlessWheel),
    Simplest(SimplestWalker),
    SimplestPump(SimplestPumped),
    Compass(CompassGait),
    SlipRun(SlipRunner),
    InvertedPendulum(InvertedPendulumWalker),
    SlipWalk(SlipWalker),
    McGeer3d(McGeer3d),
    McGeer3dRoll(McGeer3dRoll),
    McGeerRun(McGeerRunner),
    /// Walkers from files, by state dimension.
    Mech4(MechWalker<4>),
    Mech6(MechWalker<6>),
    Mech8(MechWalker<8>),
}

/// Build the model `name` with `NAME=VALUE` assignments applied to its defaults. The simplest
/// walker with a leg-length pump (`simplest --set pump=K`) is the walker with telescoping legs,
/// `simplest-pump`.
pub fn build(name: &str, assignments: &[String]) -> Result<AnyWalker> {
    let name = model_for(name, assignments);
    if !MODELS.iter().any(|m| m.name == name)
        && let Some(file) = load_file(name)?
    {
        return files::build_file(file, assignments);
    }
    let info = model_info(name)?;
    let mut params = Params::defaults(info.name, info.specs);
    for a in assignments {
        params.assign(a)?;
    }
    build_with(info, params)
}

/// The model that `name` with `assignments` builds: `simplest-pump` for `simplest` with a
/// `pump` assignment, `name` otherwise.
pub fn model_for<'a>(name: &'a str, assignments: &[String]) -> &'a str {
    let pumps = |a: &String| a.split('=').next().is_some_and(|k| k.trim() == "pump");
    if name == "simplest" && assignments.iter().any(pumps) { "simplest-pump" } else { name }
}

/// Build the model described by `info` from complete parameters.
pub fn build_with(info: &'static ModelInfo, params: Params) -> Result<AnyWalker> {
    Ok(match info.name {
        "rimless" => AnyWalker::Rimless(RimlessWheel::new(params)?),
        "simplest" => AnyWalker::Simplest(SimplestWalker::new(params)?),
        "simplest-pump" => AnyWalker::SimplestPump(SimplestPumped::new(params)?),
        "slip-run" => AnyWalker::SlipRun(SlipRunner::new(params)?),
        "inverted-pendulum" => AnyWalker::InvertedPendulum(InvertedPendulumWalker::new(params)?),
        "slip-walk" => AnyWalker::SlipWalk(SlipWalker::new(params)?),
        "mcgeer-3d" => AnyWalker::McGeer3d(McGeer3d::new(params)?),
        "mcgeer-3d-roll" => AnyWalker::McGeer3dRoll(McGeer3dRoll::new(params)?),
        "mcgeer-run" | "mcgeer-hop" => AnyWalker::McGeerRun(McGeerRunner::new(info.name, params)?),
        _ => AnyWalker::Compass(CompassGait::new(info.name, params)?),
    })
}

/// Run `$body` with `$w` bound to the concrete walker inside an [`AnyWalker`].
#[macro_export]
macro_rules! with_walker {
    ($any:expr, $w:ident => $body:expr) => {
        match $any {
            $crate::walkers::AnyWalker::Rimless($w) => $body,
            $crate::walkers::AnyWalker::Simplest($w) => $body,
            $crate::walkers::AnyWalker::SimplestPump($w) => $body,
            $crate::walkers::AnyWalker::Compass($w) => $body,
            $crate::walkers::AnyWalker::SlipRun($w) => $body,
            $crate::walkers::AnyWalker::InvertedPendulum($w) => $body,
            $crate::walkers::AnyWalker::SlipWalk($w) => $body,
            $crate::walkers::AnyWalker::McGeer3d($w) => $body,
            $crate::walkers::AnyWalker::McGeer3dRoll($w) => $body,
            $crate::walkers::AnyWalker::McGeerRun($w) => $body,
            $crate::walkers::AnyWalker::Mech4($w) => $body,
            $crate::walkers::AnyWalker::Mech6($w) => $body,
            $crate::walkers::AnyWalker::Mech8($w) => $body,
        }
    };
}
