//! The gait lab: human walking data in, joint angles, moments and powers out.
//!
//! * [`io`]: C3D (points, analogs, force plates, events), GaitAnalysisToolKit text, OpenSim
//!   TRC and MOT/STO, CSV.
//! * [`signal`]: gap filling, the zero-lag Butterworth filter with analytic derivatives,
//!   five-point differences, resampling.
//! * [`events`]: foot strike and foot off from force or from kinematics.
//! * [`anthropometry`], [`segments`], [`inverse`]: the sagittal segment model and Newton-Euler
//!   inverse dynamics; [`leg2d`] (GaitAnalysisToolKit's 2-D files) and [`trial`] (3-D C3D trials,
//!   projected onto the plane of progression) build it from data.
//! * [`segment_frames`], [`inverse3d`], [`trial3d`]: Newton-Euler in 3-D on the segments a
//!   Plug-in Gait model wrote into a C3D file, moments on the distal segment's axes.
//! * [`cycle_normalise`]: strides to 0-100 % of the gait cycle, mean and standard deviation.
//! * [`lab`]: a trial through all of it in one call ([`lab::analyse`]), as `ambler gait` runs it.

pub mod anthropometry;
pub mod cycle_normalise;
pub mod error;
pub mod events;
pub mod inverse;
pub mod inverse3d;
pub mod io;
pub mod lab;
pub mod leg2d;
pub mod segment_frames;
pub mod segments;
pub mod signal;
pub mod trial;
pub mod trial3d;
pub mod vec3;

pub use error::BiomechError;
