//! Tracking coloured markers in image sequences, as seed 002 validates its kneed walker with a
//! camera: colour thresholds ([`threshold`]), zones and connected components with their
//! centroids ([`components`], [`detect`]), identities from frame to frame ([`track`]), gap
//! filling ([`fill`]), angles with five-point rates and accelerations ([`kinematics`]); frames
//! from folders, GIFs and (through the `ffmpeg` program) videos ([`frames`], [`ffmpeg`]); a
//! synthetic camera that draws a simulated gait with a known truth ([`motion`], [`mod@render`]);
//! and the model set against the camera ([`compare`]).

pub mod compare;
pub mod components;
pub mod csv;
pub mod detect;
pub mod encode;
pub mod error;
pub mod ffmpeg;
pub mod fill;
pub mod filter;
pub mod frames;
pub mod image;
pub mod kinematics;
pub mod markerset;
pub mod motion;
pub mod raster;
pub mod render;
pub mod threshold;
pub mod track;
pub mod track_request;
pub mod tracking;

pub use error::VisionError;
pub use frames::{FrameInfo, FrameSource};
pub use image::RgbImage;
pub use markerset::MarkerSet;
pub use motion::Motion;
pub use render::{Faults, RenderOptions, Rendered, render};
pub use track::Flag;
pub use tracking::{Tracking, track_images, track_source};
