//! Joint values from Python: anything `numpy.asarray` takes (lists, float32,
//! Fortran order, strided views), or a dict `{joint: value}`, read into
//! row-major float64 with the batch shape, then checked (shape, finite
//! values, limits) before any kinematics.

use crate::adapter;
use crate::errors::{error, to_py, value_error, warn, LimitWarning};
use crate::threads::Pool;
use fwdkin::Model;
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::PyDict;
use std::borrow::Cow;

/// Configurations as row-major float64: `values[i * dof + v]`.
pub struct Configs<'py> {
    /// Keeps a borrowed array alive and locked while `values` points into it.
    _array: Option<PyReadonlyArrayDyn<'py, f64>>,
    /// The joint values.
    pub values: Cow<'py, [f64]>,
    /// The batch shape (empty for one configuration).
    pub batch: Vec<usize>,
}

impl Configs<'_> {
    /// The output shape: the batch shape followed by `tail`.
    pub fn shape(&self, tail: &[usize]) -> Vec<usize> {
        self.batch.iter().chain(tail).copied().collect()
    }
}

static ASARRAY: GILOnceCell<Py<PyAny>> = GILOnceCell::new();

/// `numpy.NAME(array)` as a float64 array.
fn numpy_call<'py>(
    py: Python<'py>,
    name: &str,
    array: &Bound<'py, PyArrayDyn<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let a = py.import("numpy")?.getattr(name)?.call1((array,))?;
    Ok(a.downcast_into::<PyArrayDyn<f64>>()?)
}

/// `numpy.asarray(obj, dtype=numpy.float64)`, without a copy for a float64 array.
fn as_f64_array<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    if let Ok(a) = obj.downcast::<PyArrayDyn<f64>>() {
        return Ok(a.clone());
    }
    let py = obj.py();
    let asarray = ASARRAY.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
        Ok(py.import("numpy")?.getattr("asarray")?.unbind())
    })?;
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "float64")?;
    let a = asarray.bind(py).call((obj,), Some(&kwargs))?;
    Ok(a.downcast_into::<PyArrayDyn<f64>>()?)
}

/// The shape `q` must have, for messages: `(7,) or (..., 7)`.
pub fn expected_shape(model: &Model) -> String {
    let n = model.dof();
    format!(
        "expected shape ({n},) or (..., {n}) for the {n} joint variable{} of '{}' ({})",
        if n == 1 { "" } else { "s" },
        model.name(),
        model.variable_names().join(", ")
    )
}

/// Reads `q`: an array-like of shape `(dof,)` or `(..., dof)`, or a dict
/// from joint name to value (missing joints at the neutral configuration: 0, quaternions 1 0 0 0).
pub fn read<'py>(model: &Model, q: &Bound<'py, PyAny>) -> PyResult<Configs<'py>> {
    if let Ok(d) = q.downcast::<PyDict>() {
        // Missing joints at the neutral configuration (quaternions 1 0 0 0).
        let mut values = model.neutral_q();
        for (k, v) in d.iter() {
            let name: String = k.extract().map_err(|_| {
                value_error(format!(
                    "q: joint names must be strings, got {}",
                    k.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?;
            let i = model.variable_id(&name).map_err(to_py)?.index();
            values[i] = v.extract().map_err(|_| {
                value_error(format!(
                    "q['{name}']: expected a number, got {}",
                    v.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?;
        }
        return Ok(Configs {
            _array: None,
            values: Cow::Owned(values),
            batch: Vec::new(),
        });
    }
    let array = as_f64_array(q).map_err(|e| {
        let py = q.py();
        if e.is_instance_of::<pyo3::exceptions::PyValueError>(py)
            || e.is_instance_of::<pyo3::exceptions::PyTypeError>(py)
        {
            value_error(format!(
                "q: not an array of numbers ({}); {}",
                e.value(py),
                expected_shape(model)
            ))
        } else {
            e
        }
    })?;
    let shape = array.shape().to_vec();
    match shape.last() {
        Some(&n) if n == model.dof() => {}
        _ => {
            return Err(value_error(format!(
                "q: {}, got {}",
                expected_shape(model),
                shape_text(&shape)
            )));
        }
    }
    // Fortran order and strided views become a C-order copy (numpy's, so
    // that an impossible size is a MemoryError, not an abort).
    let array = if array.is_c_contiguous() {
        array
    } else {
        numpy_call(q.py(), "ascontiguousarray", &array)?
    };
    if shape.len() == 1 {
        // One configuration: copied (a few numbers) while the GIL is held,
        // so that no borrow needs tracking.
        // SAFETY: C-contiguous (made so above) and not written while the GIL is held.
        let values = unsafe { array.as_slice() }
            .map(<[f64]>::to_vec)
            .map_err(|e| value_error(format!("q: {e}")))?;
        return Ok(Configs {
            _array: None,
            values: Cow::Owned(values),
            batch: Vec::new(),
        });
    }
    let array = array.readonly();
    let batch = shape[..shape.len() - 1].to_vec();
    let values: Cow<'py, [f64]> = match array.as_slice() {
        // SAFETY: the slice points into the array's buffer, which the readonly
        // borrow in `_array` keeps alive and unwritten for as long as `values`
        // exists (both are fields of the returned struct; moving the borrow
        // does not move the buffer).
        Ok(s) => Cow::Borrowed(unsafe { std::slice::from_raw_parts(s.as_ptr(), s.len()) }),
        Err(e) => return Err(value_error(format!("q: {e}"))),
    };
    Ok(Configs {
        _array: Some(array),
        values,
        batch,
    })
}

/// `(3, 6)` as Python writes a shape.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [] => "() (a scalar)".into(),
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The batch index of row `row` in batch shape `batch`, as Python writes it (`[2, 5]`).
fn row_index(batch: &[usize], mut row: usize) -> String {
    let mut idx = vec![0; batch.len()];
    for (k, &n) in batch.iter().enumerate().rev() {
        if n > 0 {
            idx[k] = row % n;
            row /= n;
        }
    }
    format!(
        "q[{}]",
        idx.iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// Checks finite values (an error naming the row and joint) and limits (a
/// `LimitWarning` per joint, or an error with `strict`).
pub fn check(
    py: Python<'_>,
    model: &Model,
    q: &Configs<'_>,
    strict: bool,
    pool: &Pool,
) -> PyResult<()> {
    let values: &[f64] = &q.values;
    // One configuration is checked faster than the GIL is released.
    let checked = if q.batch.is_empty() {
        adapter::check_rows(model, values)
    } else {
        py.allow_threads(|| crate::threads::install(pool, || adapter::check_rows(model, values)))
    };
    let at = |row: usize| {
        if q.batch.is_empty() {
            String::new()
        } else {
            format!("{}: ", row_index(&q.batch, row))
        }
    };
    if let Some((row, e)) = checked.non_finite {
        return Err(error(format!("{}{e}", at(row))));
    }
    let category = py.get_type::<LimitWarning>();
    for (v, rows, first, value) in checked.limit_hits {
        let var = &model.variables()[v];
        let Some(l) = var.limits else { continue };
        let more = if rows > 1 {
            format!(" ({rows} configurations in all)")
        } else {
            String::new()
        };
        let message = format!(
            "{}joint {}: value {value} is outside its limits [{}, {}]{more}",
            at(first),
            var.name,
            l.lower,
            l.upper
        );
        if strict {
            return Err(error(format!("{message} (strict=True)")));
        }
        warn(py, category.as_any(), &message)?;
    }
    Ok(())
}
