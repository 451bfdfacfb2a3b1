//! Every number a task template uses, derived from the body's size
//! ([`BodyFigures`]) so a 0.3 m bot and a 3 m horse get sensible ones
//! (docs/creatures.md, *Task templates*, lists the rules with two worked
//! sizes). The reference is the quad bot's hand-tuned walk challenge
//! (`quadbot-walk`: legs of about 0.29 m, a 2 Hz clock, a 3 Hz step cap,
//! 0.15 s chatter threshold, 1 s planted limit, 0.3 per step): each rule
//! reproduces its figure at that leg length and scales with the leg.

use super::body_figures::BodyFigures;

/// Gravity the templates assume (the tasks' default), m/s².
const G: f64 = 9.81;
/// The hard ceiling on any template's step-rate cap (issue 18), Hz.
pub const MAX_STEP_CAP_HZ: f64 = 3.0;
/// Each foot must step at least this often over a walk (issue 18), Hz.
pub const MIN_FOOT_STEP_HZ: f64 = 0.5;
/// *Stand* holds the root's underside at least this share of a leg clear
/// of the ground: a body that rests lower (the example spider's, 6 mm on
/// 7 cm legs) lies at rest, and would "stand" by doing nothing.
pub const STAND_CLEARANCE_SHARE: f64 = 0.25;
/// *Stand* holds the root at least this share of its rest height (unless
/// the clearance rule asks more).
pub const STAND_REST_SHARE: f64 = 0.8;

/// The derived thresholds and prices.
#[derive(Debug, Clone, PartialEq)]
pub struct TemplateScale {
    /// Leg length the rules scale from, m.
    pub leg_m: f64,
    /// The gait clock: `sqrt(g / leg) / π`, twice a pendulum of the leg's
    /// length, within 0.5–2.5 Hz.
    pub clock_hz: f64,
    /// Step-rate cap per foot: 1.6 × the clock, at most [`MAX_STEP_CAP_HZ`].
    pub step_cap_hz: f64,
    /// Shortest air time and shortest stance that do not cost: half a
    /// period of the cap each, so a foot never priced steps at most at the cap.
    pub min_phase_s: f64,
    /// A foot planted longer than this costs (2 clock periods), s.
    pub planted_s: f64,
    /// A foot off the ground longer than this ends a walk (3 periods), s.
    pub leg_up_s: f64,
    /// No foot down for this long ends a walk: a hop (quarter period), s.
    pub hop_s: f64,
    /// Half the lane width: the larger of the body size and two legs, m.
    pub lane_half_m: f64,
    /// Walking speed asked for: Froude number 0.02, `0.14 · sqrt(g · leg)`, m/s.
    pub walk_speed_m_s: f64,
    /// "Up": the root at least this high (70 % of its rest height), m.
    pub up_height_m: f64,
    /// "Up" also means below this (rest height + half a leg): a root higher
    /// is in the air, a leap (the spider's walk champions bounded to four
    /// times their rest height and never walked), m.
    pub leap_height_m: f64,
    /// "Standing" (the stand templates): the root at least this high, the
    /// larger of 80 % of its rest height and its underside
    /// [`STAND_CLEARANCE_SHARE`] of a leg clear of the ground, m.
    pub stand_height_m: f64,
    /// Whether the clearance rule set [`TemplateScale::stand_height_m`]
    /// (the body rests on its belly, so standing lifts it).
    pub stand_lifts_body: bool,
    /// A body that rests on its belly (the clearance rule set
    /// [`TemplateScale::stand_height_m`]) is paid for feet in the air in the
    /// walk only while its root is at least this high, halfway from its rest
    /// height up to standing: lying on the belly, every foot can lift for
    /// free, and the example spider's walk champions did (duty factor 0.12,
    /// sliding on the belly). `None` for a body that stands on its legs, m.
    pub carry_height_m: Option<f64>,
    /// "Level": the root's up axis at least this vertical (85 % of rest).
    pub up_y: f64,
    /// Fitness per step of a foot: a leg length shared by the feet (quad bot: 0.29 per foot).
    pub step_bonus: f64,
    /// Fitness per second per foot in the air, and the price per second
    /// per second a foot stands beyond [`TemplateScale::planted_s`]: 3.4 leg lengths shared.
    pub air_bonus: f64,
    /// Price of a touch-down or lift-off after less than [`TemplateScale::min_phase_s`]: 7 steps.
    pub chatter_price: f64,
}

fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

/// [`TemplateScale::stand_height_m`] before rounding.
fn stand_height(f: &BodyFigures) -> f64 {
    let h = f.root_height_m;
    // The root's centre above its own underside at rest.
    let half_depth = h - f.part_soles_m.first().copied().unwrap_or(0.0);
    (STAND_REST_SHARE * h).max(half_depth + STAND_CLEARANCE_SHARE * f.leg_m)
}

impl TemplateScale {
    /// The rules applied to `f`.
    pub fn of(f: &BodyFigures) -> TemplateScale {
        let leg = f.leg_m;
        let clock = round3((libm::sqrt(G / leg) / std::f64::consts::PI).clamp(0.5, 2.5));
        let cap = round3((1.6 * clock).min(MAX_STEP_CAP_HZ));
        let share = 4.0 / f.legs().max(1) as f64;
        let step_bonus = round3(leg * share);
        let stand = stand_height(f);
        let lifts = stand > STAND_REST_SHARE * f.root_height_m;
        TemplateScale {
            leg_m: round3(leg),
            clock_hz: clock,
            step_cap_hz: cap,
            // Rounded down, so a foot stepping exactly at the cap never pays.
            min_phase_s: (0.5 / cap * 1000.0).floor() / 1000.0,
            planted_s: round3(2.0 / clock),
            leg_up_s: round3(3.0 / clock),
            hop_s: round3(0.25 / clock),
            lane_half_m: round3(f.size_m.max(2.0 * leg)),
            walk_speed_m_s: round3(0.14 * libm::sqrt(G * leg)),
            up_height_m: round3(0.7 * f.root_height_m),
            leap_height_m: round3(f.root_height_m + 0.5 * leg),
            stand_height_m: round3(stand),
            stand_lifts_body: lifts,
            carry_height_m: lifts.then(|| round3(0.5 * (f.root_height_m + stand))),
            up_y: round3(0.85 * f.root_up_y),
            step_bonus,
            air_bonus: round3(3.4 * leg * share),
            chatter_price: round3(7.0 * step_bonus),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A four-legged body with `leg` m legs, `size` m long, standing with its
    /// root `leg` high.
    fn body(leg: f64, size: f64) -> BodyFigures {
        BodyFigures {
            root_height_m: leg,
            root_up_y: 1.0,
            length_m: size,
            width_m: 0.5 * size,
            size_m: size,
            height_m: 1.2 * leg,
            leg_m: leg,
            mass_kg: 10.0,
            feet: vec![1, 2, 3, 4],
            part_heights_m: vec![leg; 5],
            // The root a tenth of a leg deep, the feet on the ground.
            part_soles_m: vec![0.9 * leg, 0.0, 0.0, 0.0, 0.0],
            part_forward_m: vec![0.0; 5],
            part_side_m: vec![0.0; 5],
        }
    }

    /// The worked sizes of docs/creatures.md (*Task templates*): the quad
    /// bot's 0.29 m legs and a horse's 1.16 m (four times as long).
    #[test]
    fn the_documented_numbers_for_two_sizes() {
        let bot = TemplateScale::of(&body(0.29, 0.6));
        assert_eq!(
            (
                bot.clock_hz,
                bot.step_cap_hz,
                bot.min_phase_s,
                bot.planted_s
            ),
            (1.851, 2.962, 0.168, 1.08)
        );
        assert_eq!((bot.hop_s, bot.leg_up_s), (0.135, 1.621));
        assert_eq!((bot.lane_half_m, bot.walk_speed_m_s), (0.6, 0.236));
        assert_eq!((bot.up_height_m, bot.step_bonus), (0.203, 0.29));
        assert_eq!(bot.leap_height_m, 0.435);
        let horse = TemplateScale::of(&body(1.16, 2.4));
        assert_eq!(
            (horse.clock_hz, horse.step_cap_hz, horse.min_phase_s),
            (0.926, 1.482, 0.337)
        );
        assert_eq!((horse.lane_half_m, horse.walk_speed_m_s), (2.4, 0.472));
        // Four times the leg: half the clock (pendulum), twice the speed
        // (Froude), four times the lane and the step bonus.
        assert!((horse.clock_hz / bot.clock_hz - 0.5).abs() < 0.002);
        assert!((horse.walk_speed_m_s / bot.walk_speed_m_s - 2.0).abs() < 0.01);
        assert_eq!(horse.lane_half_m, 4.0 * bot.lane_half_m);
    }

    /// A standing body keeps 80 % of its rest height; one whose root rests
    /// on the ground (a spider's belly) is asked to lift it a quarter of a leg.
    #[test]
    fn a_body_resting_on_its_belly_stands_by_lifting_it() {
        assert_eq!(TemplateScale::of(&body(0.29, 0.6)).stand_height_m, 0.232);
        let mut spider = body(0.065, 0.43);
        spider.root_height_m = 0.032;
        spider.part_soles_m[0] = 0.006;
        // 0.026 m from centre to underside, plus 0.01625 m of clearance.
        assert_eq!(TemplateScale::of(&spider).stand_height_m, 0.042);
        // Its walk pays for feet in the air only with the body carried
        // halfway up to that; a body on its legs has no such floor.
        assert_eq!(TemplateScale::of(&spider).carry_height_m, Some(0.037));
        assert_eq!(TemplateScale::of(&body(0.29, 0.6)).carry_height_m, None);
    }

    /// Short legs would clock fast: the clock stops at 2.5 Hz and the cap at 3 Hz.
    #[test]
    fn caps_hold_for_tiny_legs() {
        let tiny = TemplateScale::of(&body(0.05, 0.1));
        assert_eq!(tiny.clock_hz, 2.5);
        assert_eq!(tiny.step_cap_hz, MAX_STEP_CAP_HZ);
        assert!(tiny.min_phase_s * 2.0 * tiny.step_cap_hz <= 1.0 + 1e-9);
    }
}
