//! # kingpin-py
//!
//! The native half of the `kingpin` Python package (PyO3 + numpy, built with maturin): the
//! Magic Formula engine on numpy arrays (GIL released, points evaluated in parallel), test-data
//! reading, the staged fit and the tyre characteristics, each a thin call into the library crate
//! that the `kingpin` binary uses. The Python layer (`python/kingpin/__init__.py`) does the
//! broadcasting, dtype conversion and the dataclasses; this module sees contiguous `float64`
//! vectors only.
//!
//! Errors are raised as `kingpin.KingpinError` with the library's message, the text the CLI
//! prints after `error:`.

use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::{OperatingPoint, TireModel, TireOutput, OUTPUT_NAMES};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

pyo3::create_exception!(
    _kingpin,
    KingpinError,
    PyException,
    "An error of Kingpin (bad file, bad input, a fit that cannot run)."
);

/// The error with its causes, as the CLI prints it after `error:` ("context: cause: ...").
fn err(e: impl Into<Box<dyn std::error::Error>>) -> PyErr {
    let e = e.into();
    let mut msg = e.to_string();
    let mut src = e.source();
    while let Some(s) = src {
        msg.push_str(": ");
        msg.push_str(&s.to_string());
        src = s.source();
    }
    KingpinError::new_err(msg)
}

/// A Magic Formula tyre (a `.tir` property file).
#[pyclass(module = "kingpin._kingpin", name = "Tire")]
#[derive(Clone)]
struct Tire {
    mf: MagicFormula,
}

#[pymethods]
impl Tire {
    /// Read a property file.
    #[staticmethod]
    fn from_tir(path: PathBuf) -> PyResult<Tire> {
        MagicFormula::from_file(&path).map(|mf| Tire { mf }).map_err(err)
    }

    /// Parse a property file's text.
    #[staticmethod]
    fn from_tir_str(text: &str) -> PyResult<Tire> {
        MagicFormula::from_tir_str(text).map(|mf| Tire { mf }).map_err(err)
    }

    /// The model's version ("MF 6.1", ...).
    #[getter]
    fn version(&self) -> String {
        self.mf.version.to_string()
    }

    /// Name (the file name and version).
    #[getter]
    fn name(&self) -> String {
        TireModel::name(&self.mf)
    }

    /// A coefficient by its key (SI), e.g. "FNOMIN", "PDY1".
    fn param(&self, key: &str) -> PyResult<f64> {
        self.mf
            .params
            .get(&key.to_ascii_uppercase())
            .ok_or_else(|| err(format!("no coefficient {key}")))
    }

    /// The property file's text (MF 6.1/6.2, SI); written to `path` atomically when given.
    #[pyo3(signature = (path=None))]
    fn to_tir(&self, path: Option<PathBuf>) -> PyResult<Option<String>> {
        let text = self.mf.to_tir();
        match path {
            None => Ok(Some(text)),
            Some(p) => {
                let tmp = p.with_extension("tir.tmp");
                std::fs::write(&tmp, &text).map_err(|e| err(format!("cannot write {}: {e}", tmp.display())))?;
                std::fs::rename(&tmp, &p).map_err(|e| err(format!("cannot write {}: {e}", p.display())))?;
                Ok(None)
            }
        }
    }

    /// `kingpin tir check` as (usable, [(severity, message), ...]).
    fn check(&self) -> (bool, Vec<(String, String)>) {
        let r = kingpin_mf::check::check(&self.mf);
        (
            r.usable(),
            r.findings
                .iter()
                .map(|f| (format!("{:?}", f.severity), f.message.clone()))
                .collect(),
        )
    }

    /// Evaluate on contiguous, equal-length float64 vectors (the Python layer broadcasts and
    /// fills in LONGVL and P = 0 for the defaults) through the column API
    /// (`MagicFormula::evaluate_columns`). `use_mode` is
    /// MFeval's (111, 121, 211, ...), None for the CLI's default; `pure` drops the combined-slip
    /// weighting. Returns the 30 outputs by the CLI's column names. The GIL is released while
    /// the points are evaluated in parallel.
    #[pyo3(signature = (fz, kappa, alpha, gamma, phit, vx, p, use_mode=None, pure=false))]
    #[allow(clippy::too_many_arguments)]
    fn eval_flat<'py>(
        &self,
        py: Python<'py>,
        fz: PyReadonlyArray1<'py, f64>,
        kappa: PyReadonlyArray1<'py, f64>,
        alpha: PyReadonlyArray1<'py, f64>,
        gamma: PyReadonlyArray1<'py, f64>,
        phit: PyReadonlyArray1<'py, f64>,
        vx: PyReadonlyArray1<'py, f64>,
        p: PyReadonlyArray1<'py, f64>,
        use_mode: Option<i64>,
        pure: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut opts = match use_mode {
            Some(m) => MfOptions::from_use_mode(m).map_err(err)?,
            None => MfOptions::default(),
        };
        if pure {
            opts.combined = false;
        }
        let cols = [&fz, &kappa, &alpha, &gamma, &phit, &vx, &p].map(|a| a.as_slice());
        let mut ins: Vec<&[f64]> = Vec::with_capacity(7);
        for c in cols {
            ins.push(c.map_err(|_| err("inputs must be contiguous float64 arrays"))?);
        }
        let n = ins[0].len();
        if ins.iter().any(|c| c.len() != n) {
            return Err(err("inputs must have the same length"));
        }
        let inputs: [&[f64]; 7] = [ins[0], ins[1], ins[2], ins[3], ins[4], ins[5], ins[6]];
        let mf = &self.mf;
        let outs = py
            .allow_threads(|| {
                let mut outs: Vec<Vec<f64>> = (0..30).map(|_| vec![0.0; n]).collect();
                let mut views: Vec<&mut [f64]> = outs.iter_mut().map(|v| v.as_mut_slice()).collect();
                mf.evaluate_columns(inputs, &opts, &mut views)?;
                Ok::<_, kingpin_mf::EvalError>(outs)
            })
            .map_err(err)?;
        let d = PyDict::new(py);
        for (name, col) in OUTPUT_NAMES.iter().zip(outs) {
            d.set_item(*name, PyArray1::from_vec(py, col))?;
        }
        Ok(d)
    }

    /// The tyre characteristics (as `kingpin analyze --json`'s), as a JSON text.
    #[pyo3(signature = (loads=None, pressure=0.0, inclination=0.0, speed=None, alpha_max=None, kappa_max=None, points=None))]
    #[allow(clippy::too_many_arguments)]
    fn characteristics_json(
        &self,
        py: Python<'_>,
        loads: Option<Vec<f64>>,
        pressure: f64,
        inclination: f64,
        speed: Option<f64>,
        alpha_max: Option<f64>,
        kappa_max: Option<f64>,
        points: Option<usize>,
    ) -> PyResult<String> {
        let mut spec = kingpin_analysis::characteristics::Spec::for_model(&self.mf);
        if let Some(l) = loads {
            spec.loads = l;
        }
        spec.pressure = pressure;
        spec.inclination = inclination;
        if let Some(v) = speed {
            spec.speed = v;
        }
        if let Some(a) = alpha_max {
            spec.alpha_max = a;
        }
        if let Some(k) = kappa_max {
            spec.kappa_max = k;
        }
        if let Some(n) = points {
            spec.points = n;
        }
        let mf = &self.mf;
        let c = py
            .allow_threads(|| kingpin_analysis::characteristics::characteristics(mf, &spec))
            .map_err(err)?;
        serde_json::to_string(&c).map_err(err)
    }

    fn __repr__(&self) -> String {
        format!("Tire({})", TireModel::name(&self.mf))
    }
}

/// Read test data (TTC .dat/.mat, TYDEX .tdx, CSV): (channels {name: array (SI, ISO-W)},
/// units {name: unit}, signals {name: signal}, meta JSON, segments JSON).
#[pyfunction]
#[pyo3(signature = (path, convention=None))]
#[allow(clippy::type_complexity)]
fn read_run<'py>(
    py: Python<'py>,
    path: PathBuf,
    convention: Option<&str>,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>, Bound<'py, PyDict>, String, String)> {
    let conv = match convention {
        Some(c) => Some(c.parse::<kingpin_tire::axes::Convention>().map_err(err)?),
        None => None,
    };
    let (run, seg) = py
        .allow_threads(|| {
            let run = kingpin_data::io::read(&path, conv, None)?;
            let seg = kingpin_data::segment::segment(&run, &kingpin_data::segment::SegmentOptions::default());
            Ok::<_, kingpin_data::DataError>((run, seg))
        })
        .map_err(err)?;
    let (channels, units, signals) = (PyDict::new(py), PyDict::new(py), PyDict::new(py));
    for c in &run.channels {
        channels.set_item(&c.name, PyArray1::from_slice(py, &c.values))?;
        units.set_item(&c.name, c.unit.to_string())?;
        if let Some(s) = c.signal {
            signals.set_item(&c.name, format!("{s:?}"))?;
        }
    }
    let meta = serde_json::json!({
        "title": run.meta.title,
        "path": run.meta.path,
        "format": run.meta.format.map(|f| format!("{f:?}")),
        "convention": format!("{:?}", run.meta.convention),
        "info": run.meta.info,
        "samples": run.len(),
        "duration_s": run.duration(),
    });
    Ok((
        channels,
        units,
        signals,
        meta.to_string(),
        serde_json::to_string(&seg).map_err(err)?,
    ))
}

/// The data options of a convention name (None: the file's default).
fn data_options(convention: Option<&str>) -> PyResult<kingpin::data::DataOptions> {
    Ok(kingpin::data::DataOptions {
        convention: match convention {
            Some(c) => Some(c.parse::<kingpin_tire::axes::Convention>().map_err(err)?),
            None => None,
        },
        ..kingpin::data::DataOptions::default()
    })
}

/// The segmentation of one test-data file after a selection (the `only` / `exclude` /
/// `select` fields of `job`, as `kingpin fit` applies them), as JSON text with the note it gives.
#[pyfunction]
#[pyo3(signature = (path, convention=None, job="{}"))]
fn select_run(py: Python<'_>, path: PathBuf, convention: Option<&str>, job: &str) -> PyResult<(String, Vec<String>)> {
    let job: kingpin::fit::FitJob = serde_json::from_str(job).map_err(|e| err(format!("selection: {e}")))?;
    let data = data_options(convention)?;
    py.allow_threads(|| -> kingpin::Result<(String, Vec<String>)> {
        let mut runs = kingpin::fit::read_runs(std::slice::from_ref(&path), &data, job.include_warmup, &mut |_| {})?;
        let mut notes = Vec::new();
        kingpin::fit::apply_selection(&mut runs, &job, &mut |p| {
            if let kingpin::fit::Progress::Note(n) = p {
                notes.push(n);
            }
        })?;
        Ok((serde_json::to_string(&runs[0].segments)?, notes))
    })
    .map_err(err)
}

/// The staged Magic Formula fit of test-data files (as `kingpin fit`, through the same front
/// end, `kingpin::fit`): (tyre, report JSON). `job` is a JSON object of `kingpin::fit::FitJob`'s
/// fields (model, stages, unloaded_radius, nominal_load, only, exclude, ...; absent ones take
/// their defaults); `convention` the data's sign convention (None: the files' default).
#[pyfunction]
#[pyo3(signature = (paths, job="{}", template=None, convention=None))]
fn fit_files(py: Python<'_>, paths: Vec<PathBuf>, job: &str, template: Option<Tire>, convention: Option<&str>) -> PyResult<(Tire, String)> {
    let job: kingpin::fit::FitJob = serde_json::from_str(job).map_err(|e| err(format!("fit options: {e}")))?;
    let data = data_options(convention)?;
    let (tire, report) = py
        .allow_threads(|| -> kingpin::Result<(Tire, String)> {
            kingpin::fit::validate(&job)?;
            let given = template.is_some();
            let template = match template {
                Some(t) => t.mf,
                None => kingpin::fit::template(&job)?,
            };
            let runs = kingpin::fit::read_runs(&paths, &data, job.include_warmup, &mut |_| {})?;
            let fit = kingpin::fit::fit_runs(runs, template, given, &job, &mut |_| {})?;
            let report = fit.to_json(None).to_string();
            Ok((Tire { mf: fit.model }, report))
        })
        .map_err(err)?;
    Ok((tire, report))
}

/// The property-file checks of the evaluating commands.
fn checks(allow_defaults: bool) -> kingpin::tyre::Checks {
    kingpin::tyre::Checks {
        allow_defaults,
        strict: false,
    }
}

/// Options from a JSON object (absent fields take their defaults), naming the command on error.
fn options<T: serde::de::DeserializeOwned>(what: &str, json: &str) -> PyResult<T> {
    serde_json::from_str(json).map_err(|e| err(format!("{what} options: {e}")))
}

/// `kingpin steer VEHICLE --json` (the analyses, and with `loads` the torque chain), as JSON
/// text; `options` is a JSON object of `kingpin::steer::SteerOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (vehicle, options="{}"))]
fn steer(py: Python<'_>, vehicle: PathBuf, options: &str) -> PyResult<String> {
    let o: kingpin::steer::SteerOptions = self::options("steer", options)?;
    py.allow_threads(|| -> kingpin::Result<String> {
        let s = kingpin::steer::Steering::run(&vehicle, &o)?;
        Ok(s.to_json()?.to_string())
    })
    .map_err(err)
}

/// `kingpin eps VEHICLE --json`, as JSON text; `options` is a JSON object of
/// `kingpin::eps::EpsOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (vehicle, options="{}"))]
fn eps(py: Python<'_>, vehicle: PathBuf, options: &str) -> PyResult<String> {
    let o: kingpin::eps::EpsOptions = self::options("eps", options)?;
    py.allow_threads(|| -> kingpin::Result<String> { Ok(kingpin::eps::EpsRun::run(&vehicle, &o)?.to_json().to_string()) })
        .map_err(err)
}

/// `kingpin lap CAR TRACK --json`, as JSON text; `options` is a JSON object of
/// `kingpin::lap::LapOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (car, track, options="{}"))]
fn lap(py: Python<'_>, car: PathBuf, track: String, options: &str) -> PyResult<String> {
    let o: kingpin::lap::LapOptions = self::options("lap", options)?;
    py.allow_threads(|| -> kingpin::Result<String> { Ok(kingpin::lap::LapRun::run(&car, &track, &o)?.to_json().to_string()) })
        .map_err(err)
}

/// `kingpin gg CAR --json`, as JSON text; `options` is a JSON object of
/// `kingpin::lap::GgOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (car, options="{}"))]
fn gg(py: Python<'_>, car: PathBuf, options: &str) -> PyResult<String> {
    let o: kingpin::lap::GgOptions = self::options("gg", options)?;
    py.allow_threads(|| -> kingpin::Result<String> { Ok(kingpin::lap::GgRun::run(&car, &o)?.to_json().to_string()) })
        .map_err(err)
}

/// `kingpin ymd VEHICLE --json`, as JSON text; `options` is a JSON object of
/// `kingpin::ymd::YmdOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (vehicle, options="{}"))]
fn ymd(py: Python<'_>, vehicle: PathBuf, options: &str) -> PyResult<String> {
    let o: kingpin::ymd::YmdOptions = self::options("ymd", options)?;
    py.allow_threads(|| -> kingpin::Result<String> { Ok(kingpin::ymd::YmdRun::run(&vehicle, &o)?.to_json().to_string()) })
        .map_err(err)
}

/// `kingpin doe STUDY --json`, as JSON text.
#[pyfunction]
#[pyo3(signature = (study, allow_defaults=false))]
fn doe(py: Python<'_>, study: PathBuf, allow_defaults: bool) -> PyResult<String> {
    py.allow_threads(|| -> kingpin::Result<String> {
        let e = kingpin::doe::evaluate(&study, None, checks(allow_defaults), &|_, _| {})?;
        Ok(e.to_json().to_string())
    })
    .map_err(err)
}

/// `kingpin rig TYRE --json` (for `test = "protocol"` the run is written to `output`), as JSON
/// text; `options` is a JSON object of `kingpin::rig::RigOptions`'s fields.
#[pyfunction]
#[pyo3(signature = (tyre, options, output=None))]
fn rig(py: Python<'_>, tyre: PathBuf, options: &str, output: Option<PathBuf>) -> PyResult<String> {
    let o: kingpin::rig::RigOptions = self::options("rig", options)?;
    py.allow_threads(|| -> kingpin::Result<String> {
        if o.test == Some(kingpin::rig::RigTest::Protocol) && output.is_none() {
            return Err(kingpin::Error::invalid("test = \"protocol\" writes a data file: give output"));
        }
        let mut r = kingpin::rig::RigRun::run(&tyre, &o)?;
        if let (Some(run), Some(out)) = (r.protocol_run(), &output) {
            kingpin_data::io::write(run, out, None)?;
            r.protocol_written(out);
        }
        Ok(r.to_json().to_string())
    })
    .map_err(err)
}

/// `kingpin study STUDY --json`: the whole chain, the report written into `report` (default:
/// a `report` folder beside the study), as JSON text.
#[pyfunction]
#[pyo3(signature = (study, report=None, allow_defaults=false))]
fn study(py: Python<'_>, study: PathBuf, report: Option<PathBuf>, allow_defaults: bool) -> PyResult<String> {
    py.allow_threads(|| -> kingpin::Result<String> {
        let out_dir = report.unwrap_or_else(|| study.parent().unwrap_or(std::path::Path::new(".")).join("report"));
        let s = kingpin::study::Study::run(&study, &out_dir, checks(allow_defaults), &mut |_| {})?;
        let page = s.report().write(&out_dir)?;
        Ok(s.to_json(&page).to_string())
    })
    .map_err(err)
}

/// For the benchmark script: seconds the Rust batch API (`MagicFormula::evaluate_batch`, all
/// threads, outputs into a `Vec<TireOutput>`) takes for the points (fz, kappa, alpha) at zero
/// inclination and turn slip, LONGVL, nominal pressure, default options.
#[pyfunction]
fn bench_batch(
    py: Python<'_>,
    tire: &Tire,
    fz: PyReadonlyArray1<'_, f64>,
    kappa: PyReadonlyArray1<'_, f64>,
    alpha: PyReadonlyArray1<'_, f64>,
) -> PyResult<f64> {
    let (fz, kappa, alpha) = (
        fz.as_slice().map_err(err)?,
        kappa.as_slice().map_err(err)?,
        alpha.as_slice().map_err(err)?,
    );
    let vx = tire.mf.params.LONGVL;
    let pts: Vec<OperatingPoint> = (0..fz.len())
        .map(|i| OperatingPoint {
            fz: fz[i],
            kappa: kappa[i],
            alpha: alpha[i],
            gamma: 0.0,
            phit: 0.0,
            vx,
            p: 0.0,
        })
        .collect();
    let mf = &tire.mf;
    py.allow_threads(|| {
        let mut out = vec![TireOutput::default(); pts.len()];
        let t0 = std::time::Instant::now();
        mf.evaluate_batch(&pts, &MfOptions::default(), &mut out)
            .map_err(|e| e.to_string())?;
        Ok::<f64, String>(t0.elapsed().as_secs_f64())
    })
    .map_err(err)
}

/// The 30 output names, in MFeval's order.
#[pyfunction]
fn output_names() -> Vec<&'static str> {
    OUTPUT_NAMES.to_vec()
}

#[pymodule]
fn _kingpin(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Tire>()?;
    m.add_function(wrap_pyfunction!(read_run, m)?)?;
    m.add_function(wrap_pyfunction!(fit_files, m)?)?;
    m.add_function(wrap_pyfunction!(select_run, m)?)?;
    m.add_function(wrap_pyfunction!(lap, m)?)?;
    m.add_function(wrap_pyfunction!(gg, m)?)?;
    m.add_function(wrap_pyfunction!(ymd, m)?)?;
    m.add_function(wrap_pyfunction!(steer, m)?)?;
    m.add_function(wrap_pyfunction!(eps, m)?)?;
    m.add_function(wrap_pyfunction!(doe, m)?)?;
    m.add_function(wrap_pyfunction!(rig, m)?)?;
    m.add_function(wrap_pyfunction!(study, m)?)?;
    m.add_function(wrap_pyfunction!(output_names, m)?)?;
    m.add_function(wrap_pyfunction!(bench_batch, m)?)?;
    m.add("KingpinError", m.py().get_type::<KingpinError>())?;
    Ok(())
}
