//! Small CSV helpers shared by the CSV formats: quote-aware splitting on `,` or `;`, and numbers
//! with a decimal point or a decimal comma, ISO 8601 times.
//!
//! Why not the `csv` crate (1.4): the CSV formats read lines from the same [`super::LineReader`]
//! as NMEA and RTKLIB (line numbers for every warning, bad bytes and CR/LF tolerated, the
//! separator chosen per line), and this splitter is its only CSV-specific part. Measured on
//! 100 000 GPS Logger rows (`cargo bench -p lidarfuse-gnss --features peers --bench peers`,
//! 2026-12-22, one thread of a 2-core AMD EPYC): the whole reader, rows to checked fixes with
//! times and sigmas, 107 ms, of which splitting is about a quarter (`perf record`); the `csv`
//! crate splits the same rows and parses four numbers of each in 24 ms. Adopting it would save
//! about 20 ms per 100 000 rows (a day of a phone at 1 Hz) at the cost of a second reading
//! path beside the line reader.

use timebase::UtcTime;

/// The separator of a header or data line: `;` if it has any, else `,`.
pub(crate) fn separator_of(line: &str) -> char {
    if line.contains(';') {
        ';'
    } else if line.contains('\t') && !line.contains(',') {
        '\t'
    } else {
        ','
    }
}

/// Splits a line on `sep`, honouring `"` quotes (a doubled `""` is a literal quote) and trimming
/// the fields. `out`'s strings are reused from line to line (no allocation per field once
/// they have grown), and a line without quotes is split by `str::split`.
pub(crate) fn split(line: &str, sep: char, out: &mut Vec<String>) {
    let mut n = 0;
    let mut next = |out: &mut Vec<String>| -> usize {
        if out.len() == n {
            out.push(String::new());
        }
        out[n].clear();
        n += 1;
        n - 1
    };
    if !line.contains('"') {
        for field in line.split(sep) {
            let i = next(out);
            out[i].push_str(field.trim());
        }
    } else {
        let mut i = next(out);
        let mut quoted = false;
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '"' if quoted && chars.peek() == Some(&'"') => {
                    out[i].push('"');
                    chars.next();
                }
                '"' => quoted = !quoted,
                c if c == sep && !quoted => {
                    trim_in_place(&mut out[i]);
                    i = next(out);
                }
                c => out[i].push(c),
            }
        }
        trim_in_place(&mut out[i]);
    }
    out.truncate(n);
}

/// `s` without its leading and trailing white space, in its own buffer.
fn trim_in_place(s: &mut String) {
    s.truncate(s.trim_end().len());
    let start = s.len() - s.trim_start().len();
    s.drain(..start);
}

/// A finite number written with a decimal point or a decimal comma; `None` when empty, not a
/// number, or NaN/infinite.
pub(crate) fn number(field: &str) -> Option<f64> {
    let t = field.trim();
    if t.is_empty() {
        return None;
    }
    let v: f64 = if t.contains(',') {
        t.replace(',', ".").parse().ok()?
    } else {
        t.parse().ok()?
    };
    v.is_finite().then_some(v)
}

/// The first of `columns` (indices into `fields`, with their names) that is written but is
/// not a finite number, as `name "text"`. Such a row or sentence is malformed, where an empty
/// field only means the receiver had no value (an altitude of `nan` was taken for "no height").
pub(crate) fn garbled(fields: &[impl AsRef<str>], columns: &[(usize, &str)]) -> Option<String> {
    columns.iter().find_map(|&(i, name)| {
        let text = fields.get(i).map_or("", |f| f.as_ref()).trim();
        (!text.is_empty() && number(text).is_none()).then(|| format!("{name} {text:?}"))
    })
}

/// An ISO 8601 date and time, `YYYY-MM-DD[T ]HH:MM:SS[.fff][Z|±HH[:MM]]`; without a zone it is
/// taken as UTC plus nothing (the caller applies any local offset). Returns the instant and
/// whether a zone was written.
pub(crate) fn iso8601(s: &str) -> Option<(UtcTime, bool)> {
    let s = s.trim();
    let (date, rest) = s.split_at_checked(10)?;
    let mut d = date.split('-');
    let y: i32 = d.next()?.parse().ok()?;
    let mo: u32 = d.next()?.parse().ok()?;
    let da: u32 = d.next()?.parse().ok()?;
    let rest = rest.strip_prefix('T').or_else(|| rest.strip_prefix(' '))?;
    let (clock, zone) = match rest.find(['Z', 'z', '+', '-']) {
        Some(i) => (&rest[..i], Some(&rest[i..])),
        None => (rest, None),
    };
    let mut hms = clock.trim().split(':');
    let h: u32 = hms.next()?.parse().ok()?;
    let mi: u32 = hms.next()?.parse().ok()?;
    let sec_text = hms.next().unwrap_or("0");
    let (whole, frac) = sec_text.split_once(['.', ',']).unwrap_or((sec_text, ""));
    let whole: u32 = whole.parse().ok()?;
    let mut nanos = 0i64;
    let mut scale = 100_000_000;
    for b in frac.bytes().take(9) {
        if !b.is_ascii_digit() {
            return None;
        }
        nanos += i64::from(b - b'0') * scale;
        scale /= 10;
    }
    let t = UtcTime::from_civil(y, mo, da, h, mi, whole, 0)?.add_nanos(nanos);
    let offset_s = match zone {
        None => return Some((t, false)),
        Some(z) if z.eq_ignore_ascii_case("z") => 0,
        Some(z) => {
            let sign = if z.starts_with('-') { -1 } else { 1 };
            let digits: String = z[1..].chars().filter(char::is_ascii_digit).collect();
            let (hh, mm) = digits.split_at_checked(2)?;
            let mm = if mm.is_empty() {
                0
            } else {
                mm.parse::<i64>().ok()?
            };
            sign * (hh.parse::<i64>().ok()? * 3600 + mm * 60)
        }
    };
    Some((t.add_nanos(-offset_s * 1_000_000_000), true))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_decimal_commas() {
        let mut f = Vec::new();
        split(r#"T,"47,4979", "19,0402","x""y""#, ',', &mut f);
        assert_eq!(f, vec!["T", "47,4979", "19,0402", "x\"y"]);
        // The strings of the line before are reused: a shorter line leaves nothing of it.
        split(" a , b ,,c ", ',', &mut f);
        assert_eq!(f, vec!["a", "b", "", "c"]);
        split(" a ;\" b ;\"", ';', &mut f);
        assert_eq!(f, vec!["a", "b ;"]);
        split("", ',', &mut f);
        assert_eq!(f, vec![""]);
        assert_eq!(number("47,4979"), Some(47.4979));
        assert_eq!(number("NaN"), None);
        assert_eq!(number(" 12.5 "), Some(12.5));
        assert_eq!(separator_of("a;b,c"), ';');
        let utc = UtcTime::from_civil(2019, 10, 14, 18, 40, 22, 250_000_000).unwrap();
        assert_eq!(iso8601("2019-10-14 18:40:22.250"), Some((utc, false)));
        assert_eq!(iso8601("2019-10-14T20:40:22.25+02:00"), Some((utc, true)));
        assert_eq!(iso8601("2019-10-14T18:40:22.25Z"), Some((utc, true)));
        assert_eq!(iso8601("2019-10-14"), None);
    }
}
