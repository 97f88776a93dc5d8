//! Reading model files: the one place every front end reads a file from.

use crate::error::{Error, Result};

/// Reads a whole file, with an [`Error::Io`] that names it.
pub(crate) fn read_bytes(path: &str) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| Error::Io {
        path: path.to_string(),
        message: e.to_string(),
    })
}

/// Reads a whole text file, with an [`Error::Io`] that names it.
pub(crate) fn read_text(path: &str) -> Result<String> {
    String::from_utf8(read_bytes(path)?).map_err(|e| Error::Io {
        path: path.to_string(),
        message: format!(
            "not UTF-8 (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
}
