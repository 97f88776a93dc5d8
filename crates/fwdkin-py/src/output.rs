//! Result arrays: a new C-contiguous float64 array of the result's shape, or
//! the caller's `out=` array after checking that it is one.

use crate::errors::value_error;
use crate::input::shape_text;
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// The array to write a result of shape `shape` into: `out` if given (a
/// writeable C-contiguous float64 array of exactly that shape), else a new one.
pub fn array<'py>(
    py: Python<'py>,
    out: Option<&Bound<'py, PyAny>>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let Some(out) = out else {
        let size = shape.iter().try_fold(1usize, |a, &b| a.checked_mul(b));
        if size.is_some_and(|n| n <= 4096) {
            // SAFETY: every caller writes every element before the array is returned.
            return Ok(unsafe { PyArrayDyn::<f64>::new(py, shape, false) });
        }
        // Large: numpy's own `empty`, so that an impossible size is a MemoryError.
        let a = py
            .import("numpy")?
            .getattr("empty")?
            .call1((shape.to_vec(),))?;
        return Ok(a.downcast_into::<PyArrayDyn<f64>>()?);
    };
    let arr = out.downcast::<PyArrayDyn<f64>>().map_err(|_| {
        value_error(format!(
            "out: expected a float64 numpy array of shape {}, got {}",
            shape_text(shape),
            out.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    if arr.shape() != shape {
        return Err(value_error(format!(
            "out: expected shape {}, got {}",
            shape_text(shape),
            shape_text(arr.shape())
        )));
    }
    if !arr.is_c_contiguous() {
        return Err(value_error(
            "out: expected a C-contiguous array (numpy.empty(shape) or numpy.ascontiguousarray)",
        ));
    }
    Ok(arr.clone())
}

/// Runs `f` on the array's elements (writeable, C order); `fresh`: the
/// array was just made by [`array`] and nothing else refers to it.
pub fn write<T>(
    arr: &Bound<'_, PyArrayDyn<f64>>,
    fresh: bool,
    f: impl FnOnce(&mut [f64]) -> T,
) -> PyResult<T> {
    if fresh {
        // SAFETY: a new C-contiguous array that no one else holds yet.
        let slice = unsafe { arr.as_slice_mut() }.map_err(|e| value_error(format!("out: {e}")))?;
        return Ok(f(slice));
    }
    let mut rw = arr.try_readwrite().map_err(|e| {
        value_error(format!(
            "out: cannot write into it ({e}); is it read-only or a view of q?"
        ))
    })?;
    let slice = rw
        .as_slice_mut()
        .map_err(|e| value_error(format!("out: {e}")))?;
    Ok(f(slice))
}
