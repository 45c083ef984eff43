//! The retractor at one end of a belt: a rewind spring while unlocked; a
//! vehicle-sensitive lock with film-spool payout; a pretensioner pulling in
//! webbing; a load limiter paying out at a force plateau. Each step it is a
//! force law on the payout p (webbing pulled out of the reel): a
//! non-decreasing staircase of force levels, which the end segment's
//! tension must meet (see [`RetractorState::levels`]).

/// Compiled retractor.
#[derive(Debug, Clone, PartialEq)]
pub struct RetractorModel {
    /// At the first point of the path (else the last).
    pub at_first: bool,
    /// Rewind force while unlocked, N.
    pub spring: f64,
    /// Pulse magnitude that locks the reel, m/s².
    pub lock_acceleration: f64,
    /// Payout between the lock and the reel holding, m.
    pub film_spool: f64,
    /// Load-limiter force, N.
    pub load_limit: Option<f64>,
    /// Load-limiter payout before it blocks, m.
    pub load_limit_stroke: f64,
    pub pretension: Option<PretensionModel>,
}

/// Compiled pretensioner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PretensionModel {
    /// Firing time, s.
    pub time: f64,
    /// Largest pull-in, m.
    pub pull_in: f64,
    /// Largest pulling force, N.
    pub force: f64,
}

/// Slack in the firing-time comparison (t is a multiple of the step), s.
const TIME_EPS: f64 = 1e-12;

/// A force level up to a payout: the reel holds `force` for p < `until`.
pub type Level = (f64, f64);

/// What the retractor has done so far in a run.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RetractorState {
    /// Webbing paid out since the start, m (negative: wound in).
    pub payout: f64,
    pub locked: bool,
    /// Payout the locked reel holds (film spool included), m.
    wall: f64,
    /// Load-limiter payout so far, m.
    limited: f64,
    /// Pretensioner: fired, and the payout it pulls in to.
    floor: Option<f64>,
    /// The pretensioner has pulled in all it can.
    spent: bool,
}

impl RetractorState {
    /// Locks the reel on the pulse and fires the pretensioner on time.
    pub fn trigger(&mut self, m: &RetractorModel, t: f64, pulse: f64) {
        if !self.locked && pulse >= m.lock_acceleration {
            self.locked = true;
            self.wall = self.payout + m.film_spool;
        }
        if let Some(p) = &m.pretension {
            if self.floor.is_none() && t >= p.time - TIME_EPS {
                self.floor = Some(self.payout - p.pull_in);
                // Firing locks the reel where it is.
                self.wall = if self.locked {
                    self.wall.min(self.payout)
                } else {
                    self.payout
                };
                self.locked = true;
            }
        }
    }

    /// The force law of this step: levels (payout bound, force) in
    /// increasing payout; at a bound the reel holds any force between the
    /// levels on either side. Returns the levels and how many are used.
    pub fn levels(&self, m: &RetractorModel) -> ([Level; 4], usize) {
        let mut out = [(f64::INFINITY, f64::INFINITY); 4];
        let mut n = 0;
        let mut push = |until: f64, force: f64| {
            out[n] = (until, force);
            n += 1;
        };
        if !self.locked {
            push(f64::INFINITY, m.spring);
            return (out, n);
        }
        match (self.floor, &m.pretension) {
            (Some(floor), Some(p)) if !self.spent => {
                push(floor, m.spring);
                push(self.wall, p.force);
            }
            _ => push(self.wall, m.spring),
        }
        if let Some(limit) = m.load_limit {
            push(self.wall + (m.load_limit_stroke - self.limited), limit);
        }
        push(f64::INFINITY, f64::INFINITY);
        (out, n)
    }

    /// Records the payout the step settled at: the load limiter's stroke and
    /// the lock following the pretensioner in.
    pub fn settle(&mut self, payout: f64) {
        self.payout = payout;
        if !self.locked {
            return;
        }
        if payout > self.wall {
            self.limited += payout - self.wall;
            self.wall = payout;
        }
        if let (Some(floor), false) = (self.floor, self.spent) {
            self.wall = self.wall.min(payout);
            if payout <= floor + 1e-12 {
                self.spent = true;
            }
        }
    }
}
