//! Library results as Python dicts (workspace, analysis).

use fwdkin::analysis::Analysis;
use fwdkin::workspace::{Size, Workspace};
use fwdkin::Model;
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A measured workspace; `points` (samples, 3) if kept.
pub fn workspace<'py>(
    py: Python<'py>,
    ws: &Workspace,
    points: Option<Vec<[f64; 3]>>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("frame", &ws.frame)?;
    d.set_item("method", ws.method.name())?;
    d.set_item("seed", ws.seed)?;
    d.set_item("samples", ws.samples)?;
    match &ws.size {
        Size::Volume { m3, error } => {
            d.set_item("volume", m3)?;
            d.set_item("area", py.None())?;
            d.set_item("error", error)?;
            d.set_item("normal", py.None())?;
        }
        Size::Area { m2, error, normal } => {
            d.set_item("volume", py.None())?;
            d.set_item("area", m2)?;
            d.set_item("error", error)?;
            d.set_item("normal", normal.to_vec().into_pyarray(py))?;
        }
    }
    let bbox: Vec<f64> = ws.bbox_min.iter().chain(&ws.bbox_max).copied().collect();
    d.set_item("bbox", bbox.into_pyarray(py).reshape([2, 3])?)?;
    d.set_item("reach", ws.max_reach)?;
    d.set_item("cell", ws.cell.to_vec().into_pyarray(py))?;
    d.set_item("occupied_cells", ws.occupied_cells)?;
    d.set_item("boundary_faces", ws.boundary_faces)?;
    let ranges = PyDict::new(py);
    for r in &ws.ranges {
        ranges.set_item(&r.name, (r.lower, r.upper))?;
    }
    d.set_item("ranges", ranges)?;
    if let Some(points) = points {
        let n = points.len();
        let flat: Vec<f64> = points.into_iter().flatten().collect();
        d.set_item("points", flat.into_pyarray(py).reshape([n, 3])?)?;
    }
    Ok(d)
}

/// A mobility and redundancy analysis.
pub fn analysis<'py>(py: Python<'py>, a: &Analysis, model: &Model) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("frame", &a.frame)?;
    d.set_item("task", &a.task.name)?;
    d.set_item("components", a.task.component_names())?;
    d.set_item("planar", a.planar)?;
    d.set_item("n", a.n)?;
    d.set_item("variables", &a.variables)?;
    d.set_item("m", a.m)?;
    d.set_item("redundant", a.redundant)?;
    d.set_item("degree_of_redundancy", a.degree)?;
    d.set_item("jacobian_rank", a.jacobian_rank)?;
    d.set_item("samples", a.samples)?;
    let sing = PyList::empty(py);
    for s in &a.singularities {
        let e = PyDict::new(py);
        e.set_item("q", s.q.clone().into_pyarray(py))?;
        e.set_item("rank", s.rank)?;
        e.set_item("swept", s.swept.map(|v| model.variables()[v].name.clone()))?;
        sing.append(e)?;
    }
    d.set_item("singularities", sing)?;
    Ok(d)
}
