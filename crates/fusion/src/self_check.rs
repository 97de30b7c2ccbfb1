//! The cloud's checks of itself, made while it is placed: each whole second's group of sweeps
//! is compared with the group a second before ([`crate::consistency`]) and, where the drive
//! passed its place before, with that pass ([`crate::revisit`]).

use crate::consistency::{Consistency, Sample, Tracker};
use crate::revisit::{RevisitTracker, Revisits};

/// Both checks' state.
#[derive(Debug, Default)]
pub struct SelfCheck {
    consistency: Tracker,
    revisits: RevisitTracker,
}

impl SelfCheck {
    /// Adds a run of sampled sweeps (in time order, after those added before): the groups they
    /// complete go through both checks.
    pub fn add_all(&mut self, sweeps: Vec<Sample>) {
        let groups = self.consistency.gather(sweeps);
        self.check(groups);
    }

    /// Both checks' figures, once the last group is in.
    pub fn finish(&mut self) -> (Consistency, Revisits) {
        let last = self.consistency.flush();
        self.check(last);
        (self.consistency.figures(), self.revisits.figures())
    }

    fn check(&mut self, groups: Vec<Sample>) {
        self.revisits.add(&groups);
        self.consistency.compare(groups);
    }
}
