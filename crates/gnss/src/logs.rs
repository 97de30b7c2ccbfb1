//! The GNSS logs of one drive, read together: each log's fixes and what reading it found,
//! refused when two name the same file or lie too far apart to be of one drive.

use std::path::Path;

use crate::{read_log, Error, Extent, Fix, ReadOptions, ReadReport, Result};

/// Every log of one drive, in the order given (the order is each fix's source index).
#[derive(Clone, Debug, Default)]
pub struct Logs {
    /// Each log's fixes, in time order.
    pub fixes: Vec<Vec<Fix>>,
    /// What reading each log found.
    pub reports: Vec<ReadReport>,
    /// Wall-clock seconds the reading took.
    pub seconds: f64,
}

impl Logs {
    /// Reads each `(log, options)`. Refuses the same file given twice (it would be fused as
    /// two receivers agreeing perfectly) and, unless `force`, two logs whose fixes lie apart
    /// by more than [`crate::EXTENT_SLACK_M`] beyond their extents (a log of another day or
    /// town given by mistake).
    ///
    /// ```no_run
    /// use lidarfuse_gnss::{Logs, ReadOptions};
    /// let phone = ReadOptions { source: 1, ..Default::default() };
    /// let logs = Logs::read(
    ///     &[("rtk.nmea".as_ref(), ReadOptions::default()), ("phone.csv".as_ref(), phone)],
    ///     false,
    /// )?;
    /// println!("{:?}: {} fixes", logs.names(), logs.fixes.iter().map(Vec::len).sum::<usize>());
    /// # Ok::<(), lidarfuse_gnss::Error>(())
    /// ```
    pub fn read(logs: &[(&Path, ReadOptions)], force: bool) -> Result<Logs> {
        let started = std::time::Instant::now();
        let mut read = Logs::default();
        for (i, (path, opts)) in logs.iter().enumerate() {
            if let Some((earlier, _)) = logs[..i].iter().find(|(e, _)| same_file(e, path)) {
                return Err(Error::SameLog {
                    path: path.to_path_buf(),
                    earlier: earlier.to_path_buf(),
                });
            }
            let log = read_log(path, opts)?;
            read.fixes.push(log.fixes);
            read.reports.push(log.report);
        }
        if !force {
            read.of_one_place()?;
        }
        read.seconds = started.elapsed().as_secs_f64();
        Ok(read)
    }

    /// The logs' file names, by source index (the trajectory files' `sources`).
    pub fn names(&self) -> Vec<String> {
        self.reports
            .iter()
            .map(|r| match r.path.file_name() {
                Some(n) => n.to_string_lossy().into_owned(),
                None => r.path.display().to_string(),
            })
            .collect()
    }

    /// The logs' paths, in order.
    pub fn paths(&self) -> Vec<&Path> {
        self.reports.iter().map(|r| r.path.as_path()).collect()
    }

    /// Refuses two logs whose extents do not meet.
    fn of_one_place(&self) -> Result<()> {
        let extents: Vec<Option<Extent>> = self.fixes.iter().map(Extent::of_fixes).collect();
        for (j, b) in extents.iter().enumerate() {
            for (i, a) in extents[..j].iter().enumerate() {
                let (Some(a), Some(b)) = (a, b) else { continue };
                if !a.meets(b) {
                    return Err(Error::LogsApart {
                        path: self.reports[j].path.clone(),
                        other: self.reports[i].path.clone(),
                        km: a.distance_m(b.lat_deg, b.lon_deg) / 1000.0,
                        radius_km: b.radius_m / 1000.0,
                        other_radius_km: a.radius_m / 1000.0,
                    });
                }
            }
        }
        Ok(())
    }
}

/// Whether two paths name one file (by device and inode on Unix, so links count too).
fn same_file(a: &Path, b: &Path) -> bool {
    outputs::same_file(a, b) || a == b
}
