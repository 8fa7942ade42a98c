//! A C3D trial's leg in 3-D from the segments its Vicon Plug-in Gait model wrote: the bones
//! `PEL` (pelvis), `{L,R}FE` (femur), `{L,R}TI` (tibia) and `{L,R}FO` (foot), each as the points
//! O, A, L, P (`crate::biomech::segment_frames`). The joint centres are the bones' own: the
//! hip at the femur's proximal point FEP, the knee at its origin FEO, the ankle at the tibia's
//! origin TIO, and the foot runs from the ankle to its origin FOO (at the toe marker).

use crate::biomech::error::{BiomechError, Result};
use crate::biomech::inverse3d::Leg3;
use crate::biomech::io::C3d;
use crate::biomech::leg2d::FilterSettings;
use crate::biomech::segment_frames::{AXES, SegmentFrames, Track3};
use crate::biomech::trial::{SagittalPlane, Side};

/// The bones of one side (with the pelvis), in the order of [`Leg3`]'s frames.
fn bones(side: Side) -> [String; 4] {
    let p = side.prefix();
    ["PEL".to_string(), format!("{p}FE"), format!("{p}TI"), format!("{p}FO")]
}

/// Every point label the 3-D model of `side` reads.
pub fn segment_labels(side: Side) -> Vec<String> {
    bones(side).iter().flat_map(|b| ['O', 'A', 'L', 'P'].map(|s| format!("{b}{s}"))).collect()
}

/// An error naming every segment label of `sides` the file lacks.
pub fn check_segments(c3d: &C3d, sides: &[Side]) -> Result<()> {
    let mut missing: Vec<String> = Vec::new();
    for &s in sides {
        for l in segment_labels(s) {
            if c3d.point_index(&l).is_err() && !missing.contains(&l) {
                missing.push(l);
            }
        }
    }
    if missing.is_empty() {
        return Ok(());
    }
    Err(BiomechError::Invalid {
        what: c3d.path.clone(),
        reason: format!(
            "3-D moments need the Plug-in Gait segments (origin, anterior, lateral and proximal points of PEL, FE, TI, FO); missing: {}",
            missing.join(", ")
        ),
    })
}

/// The filtered joint centres and segment frames of one leg.
pub fn plug_in_gait_leg(
    c3d: &C3d,
    plane: &SagittalPlane,
    side: Side,
    time: &[f64],
    f: FilterSettings,
) -> Result<Leg3> {
    let track = |label: &str| -> Result<Track3> {
        let pts = plane.marker(c3d, label)?;
        Track3::filtered(time, &pts, f.cutoff_hz, f.start, &format!("{}: {label}", c3d.path))
    };
    let mut frames = Vec::with_capacity(4);
    let mut origins = Vec::with_capacity(4);
    let mut proximal = Vec::with_capacity(4);
    for b in bones(side) {
        let o = track(&format!("{b}O"))?;
        let ends = [
            track(&format!("{b}{}", AXES[0]))?,
            track(&format!("{b}{}", AXES[1]))?,
            track(&format!("{b}{}", AXES[2]))?,
        ];
        frames.push(SegmentFrames::of(&o, &ends));
        let [_, _, p] = ends;
        origins.push(o);
        proximal.push(p);
    }
    let [pelvis, thigh, shank, foot]: [SegmentFrames; 4] = frames.try_into().expect("four bones");
    let [_, knee, ankle, toe]: [Track3; 4] = origins.try_into().expect("four bones");
    let hip = proximal.swap_remove(1);
    Ok(Leg3 { hip, knee, ankle, toe, pelvis, thigh, shank, foot })
}
