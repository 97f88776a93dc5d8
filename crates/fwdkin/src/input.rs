//! Reading model files: the one place every front end reads a file from.
//!
//! A model is read only from a regular file (or a FIFO, read as a stream) and
//! only up to a size limit, so `/dev/zero`, `/dev/urandom` or a runaway file
//! cannot make a loader allocate without bound. The limit is
//! [`DEFAULT_MAX_FILE_SIZE`] unless the environment variable
//! [`MAX_FILE_SIZE_VAR`] raises (or lowers) it.

use std::io::Read;

use crate::error::{Error, IoSource, Result};

/// The largest model file read when [`MAX_FILE_SIZE_VAR`] is not set: 256 MB.
pub const DEFAULT_MAX_FILE_SIZE: u64 = 256 * 1024 * 1024;

/// The environment variable that sets the largest model file read, in bytes
/// or with a `K`, `M` or `G` suffix (powers of 1024), e.g. `FWDKIN_MAX_FILE_SIZE=2G`.
pub const MAX_FILE_SIZE_VAR: &str = "FWDKIN_MAX_FILE_SIZE";

/// The largest model file read: [`MAX_FILE_SIZE_VAR`] when it is set to a
/// valid size, otherwise [`DEFAULT_MAX_FILE_SIZE`].
pub fn max_file_size() -> Result<u64> {
    match std::env::var(MAX_FILE_SIZE_VAR) {
        Ok(text) => parse_size(&text).ok_or_else(|| Error::InvalidArgument {
            argument: format!(
                "{MAX_FILE_SIZE_VAR}={}",
                crate::escape::terminal_text(&text)
            ),
            reason: "not a size (bytes, or a number with K, M or G)".into(),
        }),
        Err(_) => Ok(DEFAULT_MAX_FILE_SIZE),
    }
}

/// Parses `123`, `64K`, `512M`, `2G` (suffixes are powers of 1024; a trailing
/// `B` or `iB` is accepted); `None` for anything else or on overflow.
pub fn parse_size(text: &str) -> Option<u64> {
    let t = text.trim();
    let t = t
        .strip_suffix("iB")
        .or_else(|| t.strip_suffix('B'))
        .unwrap_or(t);
    let (digits, scale) = match t.char_indices().last()? {
        (i, 'k' | 'K') => (&t[..i], 1u64 << 10),
        (i, 'm' | 'M') => (&t[..i], 1 << 20),
        (i, 'g' | 'G') => (&t[..i], 1 << 30),
        (i, 't' | 'T') => (&t[..i], 1 << 40),
        _ => (t, 1),
    };
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse::<u64>().ok()?.checked_mul(scale)
}

/// The size as a person reads it: `256 MB`, `1.5 GB`, `900 bytes`.
pub fn human_size(bytes: u64) -> String {
    const UNITS: [(&str, u64); 3] = [("GB", 1 << 30), ("MB", 1 << 20), ("KB", 1 << 10)];
    for (name, unit) in UNITS {
        if bytes >= unit {
            let whole = bytes / unit;
            return if bytes % unit == 0 {
                format!("{whole} {name}")
            } else {
                format!("{:.1} {name}", bytes as f64 / unit as f64)
            };
        }
    }
    format!("{bytes} bytes")
}

fn too_large(path: &str, limit: u64) -> Error {
    Error::Io {
        path: path.to_string(),
        source: IoSource::new(
            std::io::ErrorKind::FileTooLarge,
            format!(
                "larger than the {} limit for a model file (set {MAX_FILE_SIZE_VAR}, e.g. {MAX_FILE_SIZE_VAR}=2G, to raise it)",
                human_size(limit)
            ),
        ),
    }
}

/// Reads a whole file, with an [`Error::Io`] that names it; refuses what is
/// not a regular file or FIFO and anything over [`max_file_size`].
pub(crate) fn read_bytes(path: &str) -> Result<Vec<u8>> {
    read_bytes_limited(path, max_file_size()?)
}

/// [`read_bytes`] with an explicit limit in bytes.
pub(crate) fn read_bytes_limited(path: &str, limit: u64) -> Result<Vec<u8>> {
    let io = |e: std::io::Error| Error::io(path, e);
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    let kind = meta.file_type();
    let is_fifo = {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            kind.is_fifo()
        }
        #[cfg(not(unix))]
        {
            false
        }
    };
    if kind.is_dir() {
        return Err(Error::Io {
            path: path.to_string(),
            source: IoSource::new(
                std::io::ErrorKind::IsADirectory,
                "is a directory, not a model file",
            ),
        });
    }
    if !kind.is_file() && !is_fifo {
        return Err(Error::Io {
            path: path.to_string(),
            source: IoSource::new(
                std::io::ErrorKind::InvalidInput,
                "not a regular file (a device or socket is not read as a model)",
            ),
        });
    }
    if kind.is_file() && meta.len() > limit {
        return Err(too_large(path, limit));
    }
    // The file may grow while it is read, and a FIFO has no length: read at
    // most one byte past the limit, so the limit holds either way.
    let mut bytes = Vec::with_capacity(if kind.is_file() {
        meta.len() as usize
    } else {
        0
    });
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(path, limit));
    }
    Ok(bytes)
}

/// Reads a whole text file, with an [`Error::Io`] that names it.
pub(crate) fn read_text(path: &str) -> Result<String> {
    String::from_utf8(read_bytes(path)?).map_err(|e| Error::Io {
        path: path.to_string(),
        source: IoSource::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_binary_suffixes() {
        assert_eq!(parse_size("123"), Some(123));
        assert_eq!(parse_size("64K"), Some(65536));
        assert_eq!(parse_size("512M"), Some(512 << 20));
        assert_eq!(parse_size("2G"), Some(2 << 30));
        assert_eq!(parse_size("2GiB"), Some(2 << 30));
        assert_eq!(parse_size("1.5G"), None);
        assert_eq!(parse_size("-1"), None);
        assert_eq!(parse_size(""), None);
        assert_eq!(parse_size("99999999999999999999"), None);
        assert_eq!(parse_size("99999999999T"), None);
    }

    #[test]
    fn human_sizes() {
        assert_eq!(human_size(DEFAULT_MAX_FILE_SIZE), "256 MB");
        assert_eq!(human_size(1536 << 20), "1.5 GB");
        assert_eq!(human_size(900), "900 bytes");
    }

    #[test]
    fn dev_zero_is_refused_as_not_a_regular_file() {
        let e = read_bytes_limited("/dev/zero", 1024)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("cannot read /dev/zero: not a regular file"),
            "{e}"
        );
        assert!(!e.contains('\n'));
    }

    #[test]
    fn a_file_over_the_limit_names_the_limit_and_how_to_raise_it() {
        let dir = std::env::temp_dir().join(format!("fwdkin-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.urdf");
        std::fs::write(&path, vec![b' '; 2048]).unwrap();
        let p = path.to_str().unwrap();
        let e = read_bytes_limited(p, 1024).unwrap_err().to_string();
        assert!(e.contains("larger than the 1 KB limit"), "{e}");
        assert!(e.contains("FWDKIN_MAX_FILE_SIZE"), "{e}");
        assert_eq!(read_bytes_limited(p, 2048).unwrap().len(), 2048);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_fifo_is_read_as_a_stream_up_to_the_limit() {
        let dir = std::env::temp_dir().join(format!("fwdkin-fifo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("model.urdf");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if !made.is_ok_and(|s| s.success()) {
            return; // no mkfifo here: nothing to test
        }
        let p = fifo.to_str().unwrap().to_string();
        for (len, limit, ok) in [(3000usize, 4096u64, true), (5000, 4096, false)] {
            let writer = {
                let p = p.clone();
                std::thread::spawn(move || {
                    let mut f = std::fs::OpenOptions::new().write(true).open(&p).unwrap();
                    let _ = std::io::Write::write_all(&mut f, &vec![b'x'; len]);
                })
            };
            let r = read_bytes_limited(&p, limit);
            writer.join().unwrap();
            match r {
                Ok(bytes) => assert!(ok && bytes.len() == len),
                Err(e) => assert!(
                    !ok && e.to_string().contains("larger than the 4 KB limit"),
                    "{e}"
                ),
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_directory_is_refused() {
        let e = read_bytes_limited("/", 1024).unwrap_err().to_string();
        assert_eq!(e, "cannot read /: is a directory, not a model file");
    }
}
