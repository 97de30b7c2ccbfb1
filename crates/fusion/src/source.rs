//! Where the pipeline's sweeps come from: a capture being decoded, which can test each point
//! as it decodes it, or any sequence of sweeps decoded before, tested after.

use vlp16::{Frame, FrameReader, Point};

/// A source of sweeps in capture order. `keep` is the pipeline's per-point sensor-frame test
/// (crop, range, ...); the points it rejects are left out of the sweeps returned. The same
/// test is passed on every call.
pub trait SweepSource: Send {
    /// The next sweep, `None` after the last.
    fn next_sweep(&mut self, keep: &mut impl FnMut(&Point) -> bool)
        -> Option<vlp16::Result<Frame>>;
}

/// A capture: the test runs inside the decoder, on each point before it is stored.
impl SweepSource for FrameReader<'_> {
    fn next_sweep(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Option<vlp16::Result<Frame>> {
        self.next_frame_keeping(keep).transpose()
    }
}

impl<S: SweepSource> SweepSource for &mut S {
    fn next_sweep(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Option<vlp16::Result<Frame>> {
        (**self).next_sweep(keep)
    }
}

/// Sweeps from an iterator (decoded elsewhere, made in a test): the test runs over each
/// sweep's points as it comes.
///
/// ```
/// use fusion::source::{FromFrames, SweepSource};
/// let frame = vlp16::Frame {
///     points: vec![vlp16::Point { x_m: 1.0, ..Default::default() }, vlp16::Point::default()],
///     ..Default::default()
/// };
/// let mut sweeps = FromFrames(std::iter::once(Ok(frame)));
/// let first = sweeps.next_sweep(&mut |p| p.x_m > 0.5).unwrap().unwrap();
/// assert_eq!(first.points.len(), 1);
/// assert!(sweeps.next_sweep(&mut |_| true).is_none());
/// ```
#[derive(Clone, Debug)]
pub struct FromFrames<I>(pub I);

impl<I> SweepSource for FromFrames<I>
where
    I: Iterator<Item = vlp16::Result<Frame>> + Send,
{
    fn next_sweep(
        &mut self,
        keep: &mut impl FnMut(&Point) -> bool,
    ) -> Option<vlp16::Result<Frame>> {
        let mut frame = self.0.next()?;
        if let Ok(f) = &mut frame {
            f.points.retain(|p| keep(p));
        }
        Some(frame)
    }
}
