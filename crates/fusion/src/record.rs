//! The point record lidarfuse writes: LAS 1.4 point format 6 at millimetre resolution, the
//! ASPRS classes the pipeline sets and the three extra bytes after the standard fields. The
//! writer, the COPC octree and the pictures all read these.

/// LAS coordinate resolution, metres.
pub const SCALE_M: f64 = 0.001;

/// ASPRS standard point classes (LAS 1.4 R15, table 17) the pipeline sets.
pub mod class {
    /// Created, never classified.
    pub const NEVER_CLASSIFIED: u8 = 0;
    /// Ground (the levelling's ground fit).
    pub const GROUND: u8 = 2;
    /// Low point (noise): what the outlier stage marks.
    pub const NOISE: u8 = 7;
}

/// Bytes of one record: point format 6 (ASPRS LAS 1.4 R15, table 17, 30 bytes) and the
/// extra bytes of [`EXTRA`].
pub const RECORD_LEN: usize = 30 + 7;

/// A written record's x, y and z: millimetres off its file's offsets (the record's integers).
pub(crate) fn xyz_mm(r: &[u8]) -> [i32; 3] {
    std::array::from_fn(|k| {
        i32::from_le_bytes([r[4 * k], r[4 * k + 1], r[4 * k + 2], r[4 * k + 3]])
    })
}

/// A written record's GPS time, adjusted standard: seconds since the GPS epoch minus 1e9.
pub(crate) fn adjusted_gps_s(r: &[u8]) -> f64 {
    f64::from_le_bytes(std::array::from_fn(|k| r[22 + k]))
}

/// One extra-bytes field of every record, as its Extra Bytes VLR entry describes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExtraField {
    /// Name readers know it by.
    pub name: &'static str,
    /// LAS data type (LAS 1.4 R15 table 24): 1 u8, 4 i16, 5 u32.
    pub data_type: u8,
    /// Bytes in the record.
    pub len: usize,
    /// Scale a reader applies (`value = raw * scale`), when not 1.
    pub scale: Option<f64>,
    /// What it holds, with its unit.
    pub description: &'static str,
}

/// The extra bytes after the point format 6 fields, in record order.
pub const EXTRA: [ExtraField; 3] = [
    ExtraField {
        name: "ring",
        data_type: 1,
        len: 1,
        scale: None,
        description: "laser id 0..15",
    },
    ExtraField {
        name: "vertical_angle_deg",
        data_type: 4,
        len: 2,
        scale: Some(0.01),
        description: "laser elevation, degrees",
    },
    ExtraField {
        name: "sweep",
        data_type: 5,
        len: 4,
        scale: None,
        description: "sweep index in the capture",
    },
];
