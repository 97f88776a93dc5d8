//! `fwdkin.Model`: a loaded model with numpy-in, numpy-out kinematics.

use crate::errors::{error, to_py, value_error, warn_load};
use crate::frames;
use crate::input;
use crate::{adapter, output, threads, tools};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::opspace::Coordinates;
use fwdkin::{Data, Model};
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::collections::BTreeMap;
use std::sync::Mutex;

/// A kinematic model (see the package docs; load one with `fwdkin.load`).
#[pyclass(name = "Model", module = "fwdkin", frozen)]
pub struct PyModel {
    pub(crate) model: Model,
    /// Scratch of the single-configuration path (reused: no allocation per call).
    data: Mutex<Data>,
    /// The same for single Jacobians.
    jac: Mutex<(Data, Jacobian)>,
    /// `(constructor, args, kwargs)` that rebuild the model: what pickling stores.
    recipe: Py<PyTuple>,
}

impl PyModel {
    /// Wraps `model`; `recipe` is `(kind, args, kwargs)` for [`crate::rebuild`].
    pub fn new(
        py: Python<'_>,
        model: Model,
        kind: &str,
        args: Bound<'_, PyTuple>,
        kwargs: Bound<'_, PyDict>,
    ) -> PyResult<PyModel> {
        let recipe = PyTuple::new(
            py,
            [
                kind.into_pyobject(py)?.into_any(),
                args.into_any(),
                kwargs.into_any(),
            ],
        )?;
        Ok(PyModel {
            data: Mutex::new(model.data()),
            jac: Mutex::new((model.data(), Jacobian::zeros(model.nv()))),
            model,
            recipe: recipe.unbind(),
        })
    }

    /// Reads and checks `q`, then runs `kernel(model, q, out)` with the GIL
    /// released on `threads` threads, into a result of shape `batch + tail`.
    #[allow(clippy::too_many_arguments)]
    fn batch<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        tail: &[usize],
        strict: bool,
        threads: Option<usize>,
        out: Option<&Bound<'py, PyAny>>,
        kernel: impl FnOnce(&Model, &[f64], &mut [f64]) -> fwdkin::Result<()> + Send,
    ) -> PyResult<Bound<'py, PyAny>> {
        let pool = threads::pool(threads)?;
        let configs = input::read(&self.model, q)?;
        input::check(py, &self.model, &configs, strict, &pool)?;
        let arr = output::array(py, out, &configs.shape(tail))?;
        let model = &self.model;
        let values: &[f64] = &configs.values;
        let single = configs.batch.is_empty();
        output::write(&arr, out.is_none() || single, |dst| {
            if single {
                kernel(model, values, dst)
            } else {
                py.allow_threads(|| threads::install(&pool, || kernel(model, values, dst)))
            }
        })?
        .map_err(to_py)?;
        Ok(arr.into_any())
    }
}

fn names(items: impl Iterator<Item = String>) -> Vec<String> {
    items.collect()
}

#[pymethods]
impl PyModel {
    /// Model.from_urdf_string(text, file_name=None) -> Model
    ///
    /// A model from URDF text; `file_name` (if given) is named in errors.
    /// Load warnings are issued as `fwdkin.LoadWarning`.
    #[staticmethod]
    #[pyo3(signature = (text, file_name=None))]
    fn from_urdf_string(py: Python<'_>, text: &str, file_name: Option<&str>) -> PyResult<PyModel> {
        let model = tools::from_urdf_string(text, file_name).map_err(to_py)?;
        warn_load(py, model.diagnostics())?;
        let args = PyTuple::new(
            py,
            [
                text.into_pyobject(py)?.into_any(),
                file_name.into_pyobject(py)?.into_any(),
            ],
        )?;
        PyModel::new(py, model, "urdf_string", args, PyDict::new(py))
    }

    /// Model.from_dh(table, modified=False, types=None, offsets=None, base=None, tool=None, limits=None, name="dh") -> Model
    ///
    /// A model from a DH table: `table` is (n, 4) array-like of rows θ, d, a, α
    /// (radians, metres); with `modified=True` Craig's convention (a, α are
    /// a_{i-1}, α_{i-1}). `types`: n of "R"/"P" (or "revolute"/"prismatic"),
    /// default all revolute; θ (revolute) or d (prismatic) is a constant
    /// added to the joint variable, as is `offsets[i]`. `base`, `tool`: 4×4
    /// rigid transforms T_b0 and T_ne. `limits`: (n, 2) lower, upper.
    #[staticmethod]
    #[pyo3(signature = (table, modified=false, types=None, offsets=None, base=None, tool=None, limits=None, name="dh"))]
    #[allow(clippy::too_many_arguments)]
    fn from_dh(
        py: Python<'_>,
        table: &Bound<'_, PyAny>,
        modified: bool,
        types: Option<Vec<String>>,
        offsets: Option<Vec<f64>>,
        base: Option<[[f64; 4]; 4]>,
        tool: Option<[[f64; 4]; 4]>,
        limits: Option<Vec<(f64, f64)>>,
        name: &str,
    ) -> PyResult<PyModel> {
        let np = py.import("numpy")?;
        let arr = np.call_method1("asarray", (table, "float64"))?;
        let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
        if shape.len() != 2 || shape[1] != 4 {
            return Err(value_error(format!(
                "table: expected shape (n, 4), rows of θ, d, a, α, got {}",
                input::shape_text(&shape)
            )));
        }
        let rows: Vec<[f64; 4]> = arr.call_method0("tolist")?.extract()?;
        let n = rows.len();
        let check_len = |what: &str, len: Option<usize>| match len {
            Some(l) if l != n => Err(value_error(format!(
                "{what}: expected {n} entries (one per row), got {l}"
            ))),
            _ => Ok(()),
        };
        check_len("types", types.as_ref().map(Vec::len))?;
        check_len("offsets", offsets.as_ref().map(Vec::len))?;
        check_len("limits", limits.as_ref().map(Vec::len))?;
        let mut input = Vec::with_capacity(n);
        for (i, row) in rows.into_iter().enumerate() {
            if row.iter().any(|x| !x.is_finite()) {
                return Err(error(format!("table row {i}: {row:?} is not finite")));
            }
            let prismatic = match types.as_ref().map(|t| t[i].as_str()) {
                None | Some("R" | "r" | "revolute") => false,
                Some("P" | "p" | "prismatic") => true,
                Some(other) => {
                    return Err(value_error(format!(
                        "types[{i}]: '{other}' is neither 'R' (revolute) nor 'P' (prismatic)"
                    )))
                }
            };
            input.push(tools::DhInput {
                row,
                prismatic,
                offset: offsets.as_ref().map_or(0.0, |o| o[i]),
                limits: limits.as_ref().map(|l| l[i]),
            });
        }
        let pose = |what: &str, m: Option<[[f64; 4]; 4]>| {
            m.map(|m| tools::pose_from_matrix(&m).map_err(|e| error(format!("{what}: {e}"))))
                .transpose()
        };
        let model = tools::from_dh(
            name,
            input,
            modified,
            pose("base", base)?,
            pose("tool", tool)?,
        )
        .map_err(to_py)?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("modified", modified)?;
        kwargs.set_item("types", types)?;
        kwargs.set_item("offsets", offsets)?;
        kwargs.set_item("base", base)?;
        kwargs.set_item("tool", tool)?;
        kwargs.set_item("limits", limits)?;
        kwargs.set_item("name", name)?;
        let args = PyTuple::new(py, [arr.call_method0("tolist")?])?;
        PyModel::new(py, model, "dh", args, kwargs)
    }

    /// Model.from_ets(text, params=None, name="ets") -> Model
    ///
    /// A model from an ETS string (`"Rz(q1) Tx(l1) Rz(q2) Tx(0.5)"`);
    /// `params` gives values to named lengths and angles.
    #[staticmethod]
    #[pyo3(signature = (text, params=None, name="ets"))]
    fn from_ets(
        py: Python<'_>,
        text: &str,
        params: Option<BTreeMap<String, f64>>,
        name: &str,
    ) -> PyResult<PyModel> {
        let params = params.unwrap_or_default();
        let model =
            tools::from_ets(name, text, params.clone().into_iter().collect()).map_err(to_py)?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("params", params)?;
        kwargs.set_item("name", name)?;
        let args = PyTuple::new(py, [text])?;
        PyModel::new(py, model, "ets", args, kwargs)
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        self.model.name()
    }

    /// Number of joint variables n (the length of q).
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// Joint variable names, in q order.
    #[getter]
    fn variables(&self) -> Vec<String> {
        self.model.variable_names()
    }

    /// Frame names, in model order (the order of `frames="all"`).
    #[getter]
    fn frames(&self) -> Vec<String> {
        names(self.model.frames().iter().map(|f| f.name.clone()))
    }

    /// Link names, root first.
    #[getter]
    fn links(&self) -> Vec<String> {
        names(self.model.links().iter().map(|l| l.name.clone()))
    }

    /// Joint names (fixed joints included), in model order.
    #[getter]
    fn joints(&self) -> Vec<String> {
        names(self.model.joints().iter().map(|j| j.name.clone()))
    }

    /// The end-effector frames: `tool`, else the frames of the leaf links.
    #[getter]
    fn end_effectors(&self) -> Vec<String> {
        names(
            self.model
                .end_effector_frames()
                .into_iter()
                .map(|f| self.model.frames()[f.index()].name.clone()),
        )
    }

    /// Joint limits as an (n, 2) float64 array of lower, upper (±inf where unlimited).
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v: Vec<f64> = self
            .model
            .variables()
            .iter()
            .flat_map(|v| match v.limits {
                Some(l) => [l.lower, l.upper],
                None => [f64::NEG_INFINITY, f64::INFINITY],
            })
            .collect();
        Ok(v.into_pyarray(py)
            .reshape([self.model.dof(), 2])?
            .into_any())
    }

    /// info() -> dict: name, dof, variables (name, joint, type, lower, upper,
    /// angular), joints (name, type, parent, child, mimic), links, frames
    /// (name, link), end_effectors, unbound_params.
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.model;
        let d = PyDict::new(py);
        d.set_item("name", m.name())?;
        d.set_item("dof", m.dof())?;
        let vars = PyList::empty(py);
        for v in m.variables() {
            let e = PyDict::new(py);
            e.set_item("name", &v.name)?;
            e.set_item("joint", &m.joints()[v.joint().index()].name)?;
            e.set_item(
                "type",
                tools::joint_type_name(m.joints()[v.joint().index()].joint_type),
            )?;
            e.set_item("lower", v.limits.map(|l| l.lower))?;
            e.set_item("upper", v.limits.map(|l| l.upper))?;
            e.set_item("angular", v.angular)?;
            vars.append(e)?;
        }
        d.set_item("variables", vars)?;
        let joints = PyList::empty(py);
        for j in m.joints() {
            let e = PyDict::new(py);
            e.set_item("name", &j.name)?;
            e.set_item("type", tools::joint_type_name(j.joint_type))?;
            e.set_item("parent", &m.links()[j.parent().index()].name)?;
            e.set_item("child", &m.links()[j.child().index()].name)?;
            e.set_item(
                "mimic",
                j.mimic
                    .as_ref()
                    .map(|mm| m.joints()[mm.joint().index()].name.clone()),
            )?;
            joints.append(e)?;
        }
        d.set_item("joints", joints)?;
        d.set_item("links", self.links())?;
        let fr = PyList::empty(py);
        for f in m.frames() {
            let e = PyDict::new(py);
            e.set_item("name", &f.name)?;
            e.set_item("link", &m.links()[f.link().index()].name)?;
            fr.append(e)?;
        }
        d.set_item("frames", fr)?;
        d.set_item("end_effectors", self.end_effectors())?;
        d.set_item("unbound_params", m.unbound_params().to_vec())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let m = &self.model;
        format!(
            "<fwdkin.Model '{}': {} joint variable{}, {} links, {} frames, end effector{} {}>",
            m.name(),
            m.dof(),
            if m.dof() == 1 { "" } else { "s" },
            m.links().len(),
            m.frames().len(),
            if m.end_effector_frames().len() == 1 {
                ""
            } else {
                "s"
            },
            self.end_effectors()
                .iter()
                .map(|n| format!("'{n}'"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rebuild = py.import("fwdkin._fwdkin")?.getattr("_rebuild")?;
        Ok((rebuild, self.recipe.bind(py).clone()))
    }

    /// fk(q, frame=None, *, frames=None, out=None, strict=False, threads=None) -> ndarray
    ///
    /// world_T_frame as 4×4 homogeneous matrices. q: (n,) gives (4, 4);
    /// (..., n) gives (..., 4, 4); with `frames=[...]`, `"all"` or `"ee"`
    /// (..., F, 4, 4). q may also be a dict {joint: value} (missing joints 0).
    #[pyo3(signature = (q, frame=None, *, frames=None, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn fk<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&str>,
        frames: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let sel = frames::select(&self.model, frame, frames)?;
        let idx = sel.indices();
        let tail = sel.tail(&[4, 4]);
        let configs = input::read(&self.model, q)?;
        if configs.batch.is_empty() {
            // One configuration: the scalar path with reused scratch.
            input::check(py, &self.model, &configs, strict, &None)?;
            let arr = output::array(py, out, &tail)?;
            let mut guard = self.data.try_lock();
            let mut own;
            let data: &mut Data = match guard.as_deref_mut() {
                Ok(d) => d,
                Err(_) => {
                    own = self.model.data();
                    &mut own
                }
            };
            adapter::forward_kinematics(&self.model, &configs.values, data).map_err(to_py)?;
            output::write(&arr, true, |dst| adapter::write_frames(data, &idx, dst))?;
            return Ok(arr.into_any());
        }
        drop(configs);
        self.batch(py, q, &tail, strict, threads, out, |m, q, o| {
            adapter::poses(m, &idx, q, o)
        })
    }

    /// positions(q, frame=None, *, frames=None, out=None, strict=False, threads=None) -> ndarray
    ///
    /// World positions of frames: (n,) → (3,); (..., n) → (..., 3); with `frames=` (..., F, 3).
    #[pyo3(signature = (q, frame=None, *, frames=None, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn positions<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&str>,
        frames: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let sel = frames::select(&self.model, frame, frames)?;
        let idx = sel.indices();
        self.batch(py, q, &sel.tail(&[3]), strict, threads, out, |m, q, o| {
            adapter::positions(m, &idx, q, o)
        })
    }

    /// pose_vector(q, frame=None, repr="quat", *, frames=None, out=None, strict=False, threads=None) -> ndarray
    ///
    /// Operational-space vectors x = [p; φ] with the CLI's conventions:
    /// "quat" [x, y, z, w, qx, qy, qz] (w ≥ 0), "rpy" [x, y, z, roll,
    /// pitch, yaw] (R = Rz(yaw) Ry(pitch) Rx(roll)), "zyz" [x, y, z, α, β, γ],
    /// "axis-angle" [x, y, z, ax, ay, az, angle] (angle in [0, π]), "rotvec"
    /// [x, y, z, rx, ry, rz], "planar" [px, py, φ] (planar chains only).
    /// Shape (..., k), with `frames=` (..., F, k).
    #[pyo3(signature = (q, frame=None, repr="quat", *, frames=None, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn pose_vector<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&str>,
        repr: &str,
        frames: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let coords: Coordinates = repr
            .parse()
            .map_err(|e: fwdkin::Error| value_error(format!("repr: {e}")))?;
        let sel = frames::select(&self.model, frame, frames)?;
        let idx = sel.indices();
        self.batch(
            py,
            q,
            &sel.tail(&[coords.len()]),
            strict,
            threads,
            out,
            |m, q, o| adapter::pose_vectors(m, &idx, coords, q, o),
        )
    }

    /// relative(q, a, b, *, out=None, strict=False, threads=None) -> ndarray
    ///
    /// a_T_b = (world_T_a)⁻¹ world_T_b, frame b's pose in frame a: (4, 4) or (..., 4, 4).
    #[pyo3(signature = (q, a, b, *, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn relative<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        a: &str,
        b: &str,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.model.frame_id(a).map_err(to_py)?;
        let b = self.model.frame_id(b).map_err(to_py)?;
        self.batch(py, q, &[4, 4], strict, threads, out, |m, q, o| {
            adapter::relative(m, a, b, q, o)
        })
    }

    /// jacobian(q, frame=None, reference="world", *, out=None, strict=False, threads=None) -> ndarray
    ///
    /// The geometric Jacobian [v; ω] = J q̇ (linear rows vx, vy, vz first,
    /// then wx, wy, wz), in world axes or (`reference="frame"`) the frame's
    /// own: (6, n), batched (..., 6, n).
    #[pyo3(signature = (q, frame=None, reference="world", *, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&str>,
        reference: &str,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let reference = match reference {
            "world" => Reference::WorldAligned,
            "frame" | "local" => Reference::Local,
            other => {
                return Err(value_error(format!(
                    "reference='{other}': expected 'world' or 'frame'"
                )))
            }
        };
        let f = frames::one(&self.model, frame)?;
        // 6 × nv per configuration of nq numbers (nq > nv with quaternions).
        let (n, nq) = (self.model.nv(), self.model.dof());
        if let Ok(mut scratch) = self.jac.try_lock() {
            let (data, jac) = &mut *scratch;
            return self.batch(py, q, &[6, n], strict, threads, out, |m, q, o| {
                if q.len() == nq {
                    adapter::jacobian_one(m, f, reference, q, data, jac, o)
                } else {
                    adapter::jacobians(m, f, reference, q, o)
                }
            });
        }
        self.batch(py, q, &[6, n], strict, threads, out, |m, q, o| {
            adapter::jacobians(m, f, reference, q, o)
        })
    }

    /// manipulability(q, frame=None, task=None, *, out=None, strict=False, threads=None) -> float | ndarray
    ///
    /// Yoshikawa's w = √det(J Jᵀ) of the task rows of the world Jacobian
    /// (`task`: "pose", "position", "orientation", "planar", "planar-position"
    /// or components "x,y,yaw"; default as `fwdkin jacobian`: "planar-position"
    /// for a planar chain, else "pose"). A float for q of shape (n,), else an array of the batch shape.
    #[pyo3(signature = (q, frame=None, task=None, *, out=None, strict=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn manipulability<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: Option<&str>,
        task: Option<&str>,
        out: Option<&Bound<'py, PyAny>>,
        strict: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let f = frames::one(&self.model, frame)?;
        let rows = adapter::task_rows(&self.model, f, task).map_err(to_py)?;
        let r = self.batch(py, q, &[], strict, threads, out, |m, q, o| {
            adapter::manipulability(m, f, &rows, q, o)
        })?;
        if out.is_none() && r.getattr("ndim")?.extract::<usize>()? == 0 {
            return r.call_method0("item");
        }
        Ok(r)
    }

    /// workspace(frame=None, samples=100000, method="random", seed=0, ranges=None, return_points=False, threads=None) -> dict
    ///
    /// Samples joint space ("random", "sobol" or "grid") and measures the
    /// frame's reachable positions: volume (m³) or, for a planar workspace,
    /// area (m²) and normal, with `error`, `bbox` (2, 3) [min; max], `reach`
    /// (largest distance from the base), `cell`, `occupied_cells`, `ranges`;
    /// with `return_points`, `points` (samples, 3). `ranges` {joint: (lo, hi)}
    /// replaces or supplies joint limits.
    #[pyo3(signature = (frame=None, samples=100_000, method="random", seed=0, ranges=None, return_points=false, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn workspace<'py>(
        &self,
        py: Python<'py>,
        frame: Option<String>,
        samples: u64,
        method: &str,
        seed: u64,
        ranges: Option<BTreeMap<String, (f64, f64)>>,
        return_points: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pool = threads::pool(threads)?;
        let args = tools::WorkspaceArgs {
            frame,
            method: method.to_string(),
            samples,
            seed,
            ranges: ranges
                .unwrap_or_default()
                .into_iter()
                .map(|(j, (lo, hi))| (j, lo, hi))
                .collect(),
        };
        let model = &self.model;
        let (ws, points) = py
            .allow_threads(|| {
                threads::install(&pool, || tools::workspace(model, args, return_points))
            })
            .map_err(to_py)?;
        crate::dicts::workspace(py, &ws, return_points.then_some(points))
    }

    /// symbolic(frame=None, format="text", *, name="fk", substitute_params=False) -> str
    ///
    /// world_T_frame in closed form: "text", "latex", or a dependency-free
    /// function in "python", "rust" or "c" named `name`.
    #[pyo3(signature = (frame=None, format="text", *, name="fk", substitute_params=false))]
    fn symbolic(
        &self,
        frame: Option<&str>,
        format: &str,
        name: &str,
        substitute_params: bool,
    ) -> PyResult<String> {
        let f = frames::one(&self.model, frame)?;
        let valid = name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid {
            return Err(value_error(format!("name='{name}' is not an identifier")));
        }
        tools::symbolic(
            &self.model,
            &self.model.frames()[f.index()].name,
            format,
            name,
            substitute_params,
        )
        .map_err(to_py)
    }

    /// convert(to, frame=None, *, format="toml", tolerance=1e-9) -> str
    ///
    /// The model in another description: "dh", "mdh", "poe" or "ets" (the
    /// serial chain to `frame`, as a TOML model file or, with format="text",
    /// as a table), or "urdf" (the whole model). What the target cannot
    /// hold (an equality URDF has no form for, an ill-conditioned DH table)
    /// is issued as a `UserWarning`.
    #[pyo3(signature = (to, frame=None, *, format=None, tolerance=1e-9))]
    fn convert(
        &self,
        py: Python<'_>,
        to: &str,
        frame: Option<&str>,
        format: Option<&str>,
        tolerance: f64,
    ) -> PyResult<String> {
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return Err(value_error(format!(
                "tolerance={tolerance}: expected a finite number ≥ 0"
            )));
        }
        let text = match format {
            None | Some("toml") => false,
            Some("text") => true,
            Some(other) => {
                return Err(value_error(format!(
                    "format='{other}': expected 'toml' or 'text'"
                )))
            }
        };
        let text_given = format.is_some();
        if to == "urdf" && text_given {
            return Err(error(
                "format applies to dh, mdh, poe and ets; to='urdf' writes the whole model as URDF",
            ));
        }
        let written = tools::convert(&self.model, to, frame, text, tolerance).map_err(to_py)?;
        let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
        for d in &written.diagnostics {
            crate::errors::warn(py, category.as_any(), &d.to_string())?;
        }
        Ok(written.text)
    }

    /// analyze(task=None, frame=None, *, samples=64, seed=0x5EEDC0DE, singularities=False) -> dict
    ///
    /// Mobility n, task dimension m, redundancy, the task Jacobian's generic
    /// rank over `samples` random configurations, and (with
    /// `singularities=True`) singular configurations found.
    #[pyo3(signature = (task=None, frame=None, *, samples=64, seed=0x5EED_C0DE, singularities=false))]
    fn analyze<'py>(
        &self,
        py: Python<'py>,
        task: Option<&str>,
        frame: Option<&str>,
        samples: usize,
        seed: u64,
        singularities: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let f = match frame {
            Some(name) => Some(self.model.frame_id(name).map_err(to_py)?),
            None => None,
        };
        let a =
            tools::analyze(&self.model, task, f, samples, seed, singularities).map_err(to_py)?;
        crate::dicts::analysis(py, &a, &self.model)
    }
}
