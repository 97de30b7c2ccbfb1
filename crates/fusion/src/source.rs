//! Where the pipeline's sweeps come from: a capture being decoded, which tests each point as it
//! decodes it.

use vlp16::{Point, Sweep, SweepReader};

/// A source of sweeps in capture order. `keep` is the pipeline's per-point sensor-frame test
/// (crop, range, ...); the points it rejects are left out of the sweeps returned. The same
/// test is passed on every call.
pub trait SweepSource: Send {
    /// The next sweep, `None` after the last.
    fn next_sweep(&mut self, keep: &mut impl FnMut(&Point) -> bool)
        -> Option<vlp16::Result<Sweep>>;
}

/// A capture: the test runs inside the decoder, on each point before it is stored.
impl SweepSource for SweepReader<'_> {
    fn next_sweep(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Option<vlp16::Result<Sweep>> {
        self.next_sweep_keeping(keep).transpose()
    }
}

impl<S: SweepSource> SweepSource for &mut S {
    fn next_sweep(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Option<vlp16::Result<Sweep>> {
        (**self).next_sweep(keep)
    }
}
