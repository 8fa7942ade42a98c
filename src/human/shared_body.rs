//! One body for both human models: the nine-segment body file ([`HumanBody`]) with the
//! segments of a seven-link body ([`SevenLinkBody`]), so that the two models can be compared
//! on the same body, the seven-link's spring-damper feet against the nine-segment's contact
//! constraints.
//!
//! Matched exactly: every mass, length, mass-centre position and moment of inertia of thigh,
//! shank and foot; the upper body's mass and mass-centre height (the HAT's mass centre at half
//! its length, the length twice the height); gravity; the friction coefficient; the feet's
//! contact geometry with the toes locked: the heel point at the heel spheres' lowest point and
//! the toe tip at the toe spheres', both `ankle_height` below the ankle.
//!
//! The foot of the nine-segment model is a rear foot and toes; locked, they are one rigid body
//! whose mass, mass centre and inertia are the seven-link foot's: the toes take
//! [`TOE_SHARE`] of the foot's mass, with their mass centre halfway along them and a radius
//! of gyration of [`TOE_GYRATION`] of their length, their length `l_t` and the rear foot's
//! mass-centre fraction `s` (along Winter's axis, ankle to ball) then follow from the
//! mass centre `(x_c, -h/2)`, `x_c = (x_heel + x_toe) / 2`:
//!
//! `s = (1/2 - sigma) / (1 - sigma)`, `l_t = -x_heel / (1 - 2 sigma c)` with `c = 1/2`,
//!
//! and the rear foot's inertia about its own mass centre is what the parallel-axis theorem
//! leaves of the foot's.
//!
//! Not matched: the seven-link upper body cannot rotate, the HAT can (lock its angle, a
//! [`crate::mech::multibody::Constraint::Lock`] on coordinate 2, and its inertia, which the
//! seven-link body does not have, no longer matters: it is given a radius of gyration of
//! [`HAT_GYRATION`] of its length); the seven-link's contacts are spheres whose lowest point
//! rolls along the sole as the foot tilts, the nine-segment's are points (the same points
//! while the foot is level); and the spring-damper feet have viscous friction below a slip
//! speed where the constraints hold the foot still.

use crate::human::body::{FootSegment, HumanBody, LongSegment, ToeSegment};
use crate::human::error::{HumanError, Result};
use crate::human::seven_link::{Segment, SevenLinkBody};

/// Share of the foot's mass in the toes.
pub const TOE_SHARE: f64 = 0.1;
/// The toes' radius of gyration about their mass centre, per length.
pub const TOE_GYRATION: f64 = 0.3;
/// The HAT's radius of gyration per length (irrelevant while the HAT angle is locked).
pub const HAT_GYRATION: f64 = 0.3;

/// The nine-segment body with the segments of the seven-link body `b`, its fractions taken of
/// a body of `height` \[m\] (any height in the body file's range that keeps the fractions in
/// theirs: lengths are what is matched).
pub fn nine_segment_body(b: &SevenLinkBody, height: f64) -> Result<HumanBody> {
    b.check().map_err(|e| HumanError::Invalid { what: "seven-link body".into(), reason: e.to_string() })?;
    let mass = b.upper_body.body_mass;
    let not = |reason: String| HumanError::Invalid { what: "seven-link body".into(), reason };
    if b.upper_body.com_height <= 0.0 {
        return Err(not(format!(
            "upper_body.com_height = {} m: the HAT's mass centre lies above the hips, so it must be positive",
            b.upper_body.com_height
        )));
    }
    let long = |s: &Segment| LongSegment {
        mass_fraction: s.mass / mass,
        com_fraction: s.com_fraction,
        gyration_fraction: (s.inertia / s.mass).sqrt() / s.length,
        length_fraction: s.length / height,
    };
    let f = &b.foot;
    let (heel_x, toe_x, h) = (-f.heel_behind_ankle, f.length - f.heel_behind_ankle, f.ankle_height);
    let sigma = TOE_SHARE;
    let toes = -heel_x / (1.0 - sigma);
    let ball = toe_x - toes;
    if ball <= 0.0 {
        return Err(not(format!(
            "the foot's toe ({toe_x} m in front of the ankle) is not in front of the {toes} m toes the \
             heel {} m behind the ankle asks for",
            -heel_x
        )));
    }
    // masses and mass centres (foot frame, ankle at the origin)
    let (m_t, m_r) = (sigma * f.mass, (1.0 - sigma) * f.mass);
    let s = (0.5 - sigma) / (1.0 - sigma);
    let com = [0.5 * (heel_x + toe_x), -0.5 * h];
    let rear = [s * ball, -s * h];
    let toe = [ball + 0.5 * toes, -h];
    let d2 = |p: [f64; 2]| (p[0] - com[0]).powi(2) + (p[1] - com[1]).powi(2);
    let i_t = m_t * (TOE_GYRATION * toes).powi(2);
    let i_r = f.inertia - i_t - m_t * d2(toe) - m_r * d2(rear);
    if i_r <= 0.0 {
        return Err(not(format!(
            "foot.inertia = {} kg m^2 is less than the toes and the parallel-axis terms need ({} kg m^2)",
            f.inertia,
            f.inertia - i_r
        )));
    }
    let axis = (ball * ball + h * h).sqrt();
    let body = HumanBody {
        name: "nine-segment body of a seven-link body".into(),
        source: "the seven-link body's segments (ambler::human::shared_body)".into(),
        mass_kg: mass,
        height_m: height,
        gravity: b.gravity,
        friction: b.contact.friction,
        hat: LongSegment {
            mass_fraction: b.upper_mass() / mass,
            com_fraction: 0.5,
            gyration_fraction: HAT_GYRATION,
            length_fraction: 2.0 * b.upper_body.com_height / height,
        },
        thigh: long(&b.thigh),
        shank: long(&b.shank),
        foot: FootSegment {
            mass_fraction: f.mass / mass,
            com_fraction: s,
            gyration_fraction: (i_r / m_r).sqrt() / axis,
            ankle_height_fraction: h / height,
            heel_fraction: -heel_x / height,
            ball_fraction: ball / height,
        },
        toes: ToeSegment {
            mass_share: sigma,
            com_fraction: 0.5,
            gyration_fraction: TOE_GYRATION,
            length_fraction: toes / height,
        },
    };
    body.check()?;
    Ok(body)
}
