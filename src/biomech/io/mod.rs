//! Gait data files: C3D (points, analogs, force plates, events), GaitAnalysisToolKit text,
//! OpenSim TRC and MOT/STO, and plain CSV.

pub mod c3d;
pub mod c3d_bytes;
pub mod c3d_params;
pub mod forceplate;
pub mod gatk;
pub mod mot;
pub mod table;
pub mod trc;

pub use c3d::{C3d, Event};
pub use forceplate::{ForcePlate, PlateLoad, force_plates, plate_load};
pub use table::Table;
pub use trc::MarkerSet;
