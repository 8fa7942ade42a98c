//! The human models' poses as stick figures ([`BodyFigure`]), by their forward kinematics.
//!
//! **Nine-segment model**: the HAT from the hip centre to its top (its length up the body's
//! axis), thigh (hip to knee), shank (knee to ankle), the rear foot as the triangle ankle, heel
//! point, ball (Winter's foot axis ankle to metatarsal head, and the sole heel to ball), the
//! toes from the ball to the toe tip; joint centres at hip, knee, ankle and toe joint; the
//! three contact points of each foot, filled when the phase holds them; each foot's ground
//! reaction at its centre of pressure.
//!
//! **Seven-link model**: the upper body from the hip up twice its mass centre's height, thigh,
//! shank, and the foot as ankle, heel and toe of the sole; its four sole spheres (the medial
//! and lateral ones of a pair coincide in the sagittal plane), each sphere's spring-damper
//! force at its contact point, and each foot's resultant at its centre of pressure
//! `x = sum (x_i F_yi - y_i F_xi) / sum F_yi` on `y = 0`.

use super::human_scene::{AppliedForce, BodyFigure, P2};
use crate::human::error::Result;
use crate::human::nine_segment::{FootLoad, NineSegment, Phase};
use crate::human::seven_link::{NQ, SevenLink};
use crate::human::seven_link_sim::Workspace;
use crate::mech::multibody::{
    Constraint, compliant_forces, contact_point, forward_kinematics, point_position,
};

fn p2(p: [f64; 3]) -> P2 {
    (p[0], p[1])
}

/// A foot's ground reaction at its centre of pressure, if it pushes on the ground.
pub fn load_arrow(l: &FootLoad) -> Option<AppliedForce> {
    (l.force[1] > 0.0 && l.cop.is_finite())
        .then_some(AppliedForce { at: (l.cop, 0.0), force: (l.force[0], l.force[1]) })
}

/// The nine-segment model at `q`, its contacts held as `phase` holds them (none without a
/// phase), with the feet's ground reactions `loads` (left, right).
pub fn nine_segment_figure(
    model: &mut NineSegment,
    q: &[f64],
    phase: Option<&Phase>,
    loads: &[FootLoad; 2],
) -> Result<BodyFigure> {
    let zero = vec![0.0; model.tree.model.nv];
    forward_kinematics(&model.tree.model, &mut model.data, q, &zero)?;
    let (m, d, tree) = (&model.tree.model, &model.data, &model.tree);
    let at = |body: usize, p: [f64; 3]| p2(point_position(d, body, p));
    let held: Vec<usize> = match phase {
        Some(ph) => model
            .constraints(ph)
            .iter()
            .filter_map(|c| match *c {
                Constraint::Contact(k) | Constraint::ContactNormal(k) => Some(k),
                Constraint::Lock(_) => None,
            })
            .collect(),
        None => Vec::new(),
    };
    let hip = at(tree.hat, [0.0; 3]);
    let mut fig = BodyFigure::default();
    fig.segments.push((hip, at(tree.hat, [0.0, tree.lengths.hat, 0.0])));
    fig.joints.push(hip);
    for leg in &tree.legs {
        let knee = at(leg.shank, [0.0; 3]);
        let ankle = at(leg.foot, [0.0; 3]);
        let ball = at(leg.toes, [0.0; 3]);
        let heel = p2(contact_point(m, d, leg.heel));
        let toe = p2(contact_point(m, d, leg.toe_tip));
        fig.segments.extend([
            (hip, knee),
            (knee, ankle),
            (ankle, heel),
            (heel, ball),
            (ankle, ball),
            (ball, toe),
        ]);
        fig.joints.extend([knee, ankle, ball]);
        for k in [leg.heel, leg.ball, leg.toe_tip] {
            fig.contacts.push((p2(contact_point(m, d, k)), held.contains(&k)));
        }
    }
    fig.loads = loads.iter().filter_map(load_arrow).collect();
    Ok(fig)
}

/// The seven-link model at `(q, v)` with its spring-damper contact forces (computed in `ws`,
/// the model's workspace).
pub fn seven_link_figure(
    sl: &SevenLink,
    ws: &mut Workspace,
    q: &[f64; NQ],
    v: &[f64; NQ],
) -> Result<BodyFigure> {
    forward_kinematics(&sl.model, &mut ws.data, q, v)?;
    compliant_forces(&ws.data, &sl.spheres, &sl.ground, &mut ws.contacts, &mut ws.f_ext);
    let d = &ws.data;
    let at = |body: usize, p: [f64; 3]| p2(point_position(d, body, p));
    let f = &sl.body.foot;
    let (heel_x, toe_x) = (-f.heel_behind_ankle, f.length - f.heel_behind_ankle);
    let mut fig = BodyFigure::default();
    let parent = |b: usize| sl.model.parent[b].unwrap_or(b);
    let upper = parent(parent(parent(sl.feet[0])));
    let hip = at(upper, [0.0; 3]);
    fig.segments.push((hip, at(upper, [0.0, 2.0 * sl.body.upper_body.com_height, 0.0])));
    fig.joints.push(hip);
    for foot in sl.feet {
        let shank = parent(foot);
        let knee = at(shank, [0.0; 3]);
        let ankle = at(foot, [0.0; 3]);
        let heel = at(foot, [heel_x, -f.ankle_height, 0.0]);
        let toe = at(foot, [toe_x, -f.ankle_height, 0.0]);
        fig.segments.extend([(hip, knee), (knee, ankle), (ankle, heel), (heel, toe), (ankle, toe)]);
        fig.joints.extend([knee, ankle]);
        let mut wrench = [0.0; 3];
        for (s, c) in sl.spheres.iter().zip(&ws.contacts).filter(|(s, _)| s.body == foot) {
            fig.spheres.push((at(s.body, s.centre), s.radius));
            fig.contacts.push((p2(c.point), c.normal_force > 0.0));
            if c.normal_force > 0.0 {
                fig.point_forces.push(AppliedForce { at: p2(c.point), force: (c.force[0], c.force[1]) });
            }
            wrench[0] += c.force[0];
            wrench[1] += c.force[1];
            wrench[2] += c.point[0] * c.force[1] - c.point[1] * c.force[0];
        }
        fig.loads.extend(load_arrow(&FootLoad::from_wrench(wrench)));
    }
    Ok(fig)
}
