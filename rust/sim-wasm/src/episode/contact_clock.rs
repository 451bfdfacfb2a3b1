//! Which parts touch the world, and for how long: the `contact`,
//! `since_contact` and `contact_seconds` slots (see `model/slots.rs`). Read
//! once per step, so the sensors, slots and gait all see the same value.

/// Per part: touching now, and the last frames it touched and was off the world.
#[derive(Debug, Clone)]
pub(super) struct ContactClock {
    touching: Vec<bool>,
    /// The last frame each part touched the world (0 before any touch).
    last_touch: Vec<u32>,
    /// The last frame each part was off the world (0 before any).
    last_air: Vec<u32>,
}

impl ContactClock {
    /// `parts` parts, none touching, both clocks at frame 0.
    pub(super) fn new(parts: usize) -> ContactClock {
        ContactClock {
            touching: vec![false; parts],
            last_touch: vec![0; parts],
            last_air: vec![0; parts],
        }
    }

    /// Records whether each part touches the world at `frame`.
    pub(super) fn record(&mut self, frame: u32, mut touches: impl FnMut(usize) -> bool) {
        for i in 0..self.touching.len() {
            let touch = touches(i);
            self.touching[i] = touch;
            if touch {
                self.last_touch[i] = frame;
            } else {
                self.last_air[i] = frame;
            }
        }
    }

    /// Whether part `i` touches the world now.
    pub(super) fn touching(&self, i: usize) -> bool {
        self.touching.get(i).copied().unwrap_or(false)
    }

    /// Frames since part `i` last touched the world (0 while it touches;
    /// before its first touch, since the episode start).
    pub(super) fn frames_since_contact(&self, i: usize, frame: u32) -> u32 {
        frame.saturating_sub(self.last_touch.get(i).copied().unwrap_or(0))
    }

    /// Frames part `i` has touched the world without a break (0 while it is
    /// off it; touching from the start counts from the episode start).
    pub(super) fn frames_in_contact(&self, i: usize, frame: u32) -> u32 {
        if !self.touching(i) {
            return 0;
        }
        frame.saturating_sub(self.last_air.get(i).copied().unwrap_or(0))
    }
}
