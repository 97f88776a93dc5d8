//! `fwdkin._fwdkin`, the native half of the `fwdkin` Python package: the
//! library's models and kinematics with numpy arrays in and out, batches
//! across cores with the GIL released. The package does no kinematics of its
//! own; [`adapter`] and [`tools`] hold every call into the library.

mod adapter;
mod dicts;
mod errors;
mod frames;
mod input;
mod model;
mod output;
mod threads;
mod tools;

use errors::{to_py, warn_load};
use model::PyModel;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// load(spec, *, xacro_args=None, package_paths=None) -> Model
///
/// A model from `builtin:NAME` or a file: URDF, xacro (`*.xacro`), MJCF or a
/// fwdkin TOML model file (the formats of the `fwdkin` command). `spec` may
/// be a str or os.PathLike; `xacro_args` {name: value} override `<xacro:arg>`
/// defaults; `package_paths` are searched for `package://` and `$(find PKG)`. Load warnings are issued as `fwdkin.LoadWarning`;
/// a missing file raises FileNotFoundError, a bad one `fwdkin.Error` with
/// file:line:column.
#[pyfunction]
#[pyo3(signature = (spec, *, xacro_args=None, package_paths=None))]
fn load(
    py: Python<'_>,
    spec: &Bound<'_, PyAny>,
    xacro_args: Option<std::collections::BTreeMap<String, String>>,
    package_paths: Option<Vec<std::path::PathBuf>>,
) -> PyResult<PyModel> {
    let spec: String = match spec.extract::<String>() {
        Ok(s) => s,
        Err(_) => py
            .import("os")?
            .call_method1("fspath", (spec,))?
            .extract()?,
    };
    let xacro_args: Vec<(String, String)> = xacro_args.unwrap_or_default().into_iter().collect();
    let package_paths: Vec<String> = package_paths
        .unwrap_or_default()
        .into_iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let model = tools::load(&spec, xacro_args.clone(), package_paths.clone()).map_err(to_py)?;
    warn_load(py, model.diagnostics())?;
    // A URDF file pickles as its text (no file needed to unpickle); other
    // files by their absolute path and options.
    if tools::is_urdf_file(&spec) {
        if let Ok(text) = std::fs::read_to_string(&spec) {
            let args = PyTuple::new(py, [text, spec.clone()])?;
            return PyModel::new(py, model, "urdf_string", args, PyDict::new(py));
        }
    }
    let spec_abs = if spec.starts_with("builtin:") {
        spec.clone()
    } else {
        std::path::absolute(&spec)
            .map(|p| p.to_string_lossy().into_owned())
            .unwrap_or(spec.clone())
    };
    let kwargs = PyDict::new(py);
    kwargs.set_item(
        "xacro_args",
        xacro_args
            .into_iter()
            .collect::<std::collections::BTreeMap<_, _>>(),
    )?;
    kwargs.set_item("package_paths", package_paths)?;
    PyModel::new(py, model, "load", PyTuple::new(py, [spec_abs])?, kwargs)
}

/// builtins() -> dict[str, str]
///
/// The built-in models (load them as `builtin:NAME`) and their descriptions.
#[pyfunction]
fn builtins(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    for (name, description) in fwdkin::builtin::BUILTINS {
        d.set_item(name, description)?;
    }
    Ok(d)
}

/// Rebuilds a pickled model from its recipe `(kind, args, kwargs)`.
#[pyfunction]
fn _rebuild<'py>(
    py: Python<'py>,
    kind: &str,
    args: &Bound<'py, PyTuple>,
    kwargs: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyAny>> {
    let module = py.import("fwdkin._fwdkin")?;
    let model = module.getattr("Model")?;
    let f = match kind {
        "load" => module.getattr("load")?,
        "urdf_string" => model.getattr("from_urdf_string")?,
        "dh" => model.getattr("from_dh")?,
        "ets" => model.getattr("from_ets")?,
        other => {
            return Err(errors::error(format!(
                "cannot unpickle a model made by '{other}'"
            )))
        }
    };
    // Warnings were shown when the model was first loaded.
    let warnings = py.import("warnings")?;
    let catch = warnings.call_method0("catch_warnings")?;
    catch.call_method0("__enter__")?;
    warnings.call_method1("simplefilter", ("ignore",))?;
    let result = f.call(args, Some(kwargs));
    catch.call_method1("__exit__", (py.None(), py.None(), py.None()))?;
    result
}

/// The native module.
#[pymodule]
fn _fwdkin(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PyModel>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(builtins, m)?)?;
    m.add_function(wrap_pyfunction!(_rebuild, m)?)?;
    m.add("Error", py.get_type::<errors::Error>())?;
    m.add("LoadWarning", py.get_type::<errors::LoadWarning>())?;
    m.add("LimitWarning", py.get_type::<errors::LimitWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
