//! How library errors and warnings reach Python: `fwdkin.Error` (a
//! `ValueError`) with the library's one-line message, the `OSError`
//! subclasses for files, and `warnings.warn` for load and limit warnings.

use pyo3::exceptions::{
    PyFileNotFoundError, PyIsADirectoryError, PyPermissionError, PyUserWarning, PyValueError,
};
use pyo3::prelude::*;
use std::ffi::CString;

pyo3::create_exception!(
    fwdkin,
    Error,
    PyValueError,
    "A fwdkin error: bad model text (with file:line:column), an unknown frame or joint, \
     non-finite joint values, ... The message is the library's one line."
);
pyo3::create_exception!(
    fwdkin,
    LoadWarning,
    PyUserWarning,
    "A warning from a front end while loading a model (e.g. a URDF joint without <limit>)."
);
pyo3::create_exception!(
    fwdkin,
    LimitWarning,
    PyUserWarning,
    "Joint values outside their limits (an error instead with strict=True)."
);

/// The library names its options (`LoadOptions::xacro_args`); Python users
/// write this package's keyword arguments. One table, applied to every error
/// and warning the package raises (the command line has its own, in
/// fwdkin-cli's `common.rs`); the mechanism is [`fwdkin::error::reword`].
const LIBRARY_TO_PYTHON: &[(&str, &str)] = &[
    (
        " (LoadOptions::xacro_args)",
        " (fwdkin.load(..., xacro_args={NAME: VALUE}))",
    ),
    (
        "give a package path, LoadOptions::package_paths",
        "give fwdkin.load(..., package_paths=[DIR])",
    ),
    (
        "Options::substitute_params",
        "symbolic(..., substitute_params=True)",
    ),
    ("DeriveOptions::tolerance", "convert(..., tolerance=...)"),
    (
        "write it as MJCF (export::mjcf) instead",
        "convert(to='urdf') cannot write it (the fwdkin command writes MJCF: convert --to mjcf)",
    ),
];

/// `message` with the library's option names replaced by this package's keywords.
pub fn in_python_words(message: &str) -> String {
    fwdkin::error::reword(message, LIBRARY_TO_PYTHON)
}

/// A library error as a Python exception: files that are missing, not
/// readable or folders as the matching `OSError`, everything else as `fwdkin.Error`.
pub fn to_py(e: fwdkin::Error) -> PyErr {
    let text = in_python_words(&e.to_string());
    if let fwdkin::Error::Io { path, .. } = &e {
        // The library's message is for people; the kind is read off the path.
        match std::fs::metadata(path) {
            Err(m) if m.kind() == std::io::ErrorKind::NotFound => {
                return PyFileNotFoundError::new_err(text)
            }
            Err(m) if m.kind() == std::io::ErrorKind::PermissionDenied => {
                return PyPermissionError::new_err(text)
            }
            Ok(m) if m.is_dir() => return PyIsADirectoryError::new_err(text),
            Ok(_)
                if std::fs::File::open(path)
                    .is_err_and(|o| o.kind() == std::io::ErrorKind::PermissionDenied) =>
            {
                return PyPermissionError::new_err(text)
            }
            _ => {}
        }
    }
    Error::new_err(text)
}

/// A `fwdkin.Error` with a message of our own (about the Python arguments).
pub fn error(message: impl Into<String>) -> PyErr {
    Error::new_err(message.into())
}

/// A plain `ValueError` (a wrong shape or argument value).
pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// `warnings.warn(message, category)`, attributed to the caller's line.
pub fn warn(py: Python<'_>, category: &Bound<'_, PyAny>, message: &str) -> PyResult<()> {
    let message = in_python_words(message);
    let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
    PyErr::warn(py, category, &message, 1)
}

/// Issues the front end's load warnings as `fwdkin.LoadWarning`s.
pub fn warn_load(py: Python<'_>, diagnostics: &[fwdkin::Diagnostic]) -> PyResult<()> {
    let category = py.get_type::<LoadWarning>();
    for d in diagnostics {
        warn(py, category.as_any(), &d.to_string())?;
    }
    Ok(())
}
