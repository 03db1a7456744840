//! `certify_grasp._native`: the Python bindings of the certify-grasp library, kept thin.
//! Each function converts its Python arguments to the library's exact types, calls the one
//! library function that the command line calls too, and converts the result back, exact
//! numbers as `fractions.Fraction`. Errors are `CertifyGraspError` with the command line's
//! message; a panic inside the library is caught here and raised as one too.

use certify_grasp::check::{check_file, CheckError};
use certify_grasp::cli::{Cli, Command};
use certify_grasp::formats::claims::{claims_of_record, read_claims_file, ClaimsFileRecord};
use certify_grasp::formats::contacts::{build_grasp, torque_frame, ContactSpec, Friction};
use certify_grasp::formats::exact::Exact;
use certify_grasp::formats::region_claims::{
    read_region_claims_file, region_claims_of_record, RegionClaimsFileRecord,
};
use certify_grasp::formats::{from_text, from_value, read_text, FormatError};
use certify_grasp::grasp::coulomb::{cone_verdict, ConeVerdict};
use certify_grasp::grasp::verdict::{decide_grasp, rank_profile, Certificate};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::oracle;
use certify_grasp::quality::record::QualityRecord;
use certify_grasp::quality::{Metric, QualityError};
use clap::Parser;
use num_bigint::BigInt;
use num_rational::BigRational;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::{Map, Value};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

create_exception!(
    _native,
    CertifyGraspError,
    PyValueError,
    "Bad input or a failure to decide: the message is the command line's."
);

fn error(message: impl std::fmt::Display) -> PyErr {
    CertifyGraspError::new_err(message.to_string())
}

/// Runs `f` with the interpreter released, turning a panic into a `CertifyGraspError`.
fn guarded<T: Send>(py: Python<'_>, f: impl FnOnce() -> Result<T, String> + Send) -> PyResult<T> {
    py.detach(|| catch_unwind(AssertUnwindSafe(f)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            error(format!("internal error (please report it): {what}"))
        })?
        .map_err(error)
}

// ---------------------------------------------------------------------------------------
// Python numbers to exact rationals

/// An exact number from a Python value: `float` (and numpy floats up to 64 bits, read as
/// the dyadic rational they are), `int`, `fractions.Fraction` (anything with integer
/// `numerator` and `denominator`), or a string such as `"1/3"`, `"0.1"`, `"1e-3"`.
fn exact(obj: &Bound<'_, PyAny>) -> Result<Q, String> {
    if obj.is_instance_of::<PyBool>() {
        return Err(format!("expected a number, found the bool {obj}"));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        let x = f.value();
        return Q::from_f64_exact(x).ok_or_else(|| format!("{x} is not a finite number"));
    }
    if let Ok(i) = obj.cast::<PyInt>() {
        let n: BigInt = i.extract().map_err(|e: PyErr| e.to_string())?;
        return Ok(Q::from_bigint(n));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        let text: String = s.extract().map_err(|e: PyErr| e.to_string())?;
        return Q::parse(&text).map_err(|e| e.to_string());
    }
    if let Some(item) = numpy_scalar(obj)? {
        // Once: an `item()` that returns another array-like object would recurse forever.
        if item.hasattr("dtype").unwrap_or(false) {
            return Err(format!("{}.item() is not a Python number", type_name(obj)));
        }
        return exact(&item);
    }
    if let (Ok(n), Ok(d)) = (obj.getattr("numerator"), obj.getattr("denominator")) {
        if let (Ok(n), Ok(d)) = (n.cast::<PyInt>(), d.cast::<PyInt>()) {
            let (n, d): (BigInt, BigInt) = (
                n.extract().map_err(|e: PyErr| e.to_string())?,
                d.extract().map_err(|e: PyErr| e.to_string())?,
            );
            return Q::from_bigints(n, d).ok_or_else(|| format!("{obj} has denominator 0"));
        }
    }
    Err(format!(
        "expected a number (float, int, fractions.Fraction or a string such as \"1/3\"), \
         found {}",
        type_name(obj)
    ))
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "an unknown type".to_string())
}

/// The Python scalar of a numpy scalar (`np.float32(0.5).item()` is the float 0.5), refusing
/// floats wider than a double, whose values a double cannot hold.
fn numpy_scalar<'py>(obj: &Bound<'py, PyAny>) -> Result<Option<Bound<'py, PyAny>>, String> {
    let Ok(dtype) = obj.getattr("dtype") else {
        return Ok(None);
    };
    if obj.hasattr("shape").unwrap_or(false) && obj.hasattr("tolist").unwrap_or(false) {
        let ndim: usize = obj.getattr("ndim").and_then(|n| n.extract()).unwrap_or(1);
        if ndim > 0 {
            return Ok(None);
        }
    }
    check_dtype(&dtype)?;
    obj.call_method0("item")
        .map(Some)
        .map_err(|e| e.to_string())
}

/// Refuses numpy floats wider than 64 bits and complex numbers.
fn check_dtype(dtype: &Bound<'_, PyAny>) -> Result<(), String> {
    let kind: String = dtype
        .getattr("kind")
        .and_then(|k| k.extract())
        .unwrap_or_default();
    let size: usize = dtype
        .getattr("itemsize")
        .and_then(|k| k.extract())
        .unwrap_or(0);
    match kind.as_str() {
        "f" if size > 8 => Err(format!(
            "numpy {dtype} values do not fit a double and are not read; convert them to \
             float64 or to fractions.Fraction"
        )),
        "c" => Err("complex numbers are not coordinates".to_string()),
        _ => Ok(()),
    }
}

/// The items of a sequence (a list, a tuple, or a numpy array by `tolist`).
fn items<'py>(obj: &Bound<'py, PyAny>) -> Result<Vec<Bound<'py, PyAny>>, String> {
    if let Ok(dtype) = obj.getattr("dtype") {
        if obj.hasattr("tolist").unwrap_or(false) {
            check_dtype(&dtype)?;
            let list = obj.call_method0("tolist").map_err(|e| e.to_string())?;
            // Once: a `tolist()` that returns another array-like object would recurse forever.
            if list.hasattr("dtype").unwrap_or(false) {
                return Err(format!("{}.tolist() is not a list", type_name(obj)));
            }
            return items(&list);
        }
    }
    if let Ok(list) = obj.cast::<PyList>() {
        return Ok(list.iter().collect());
    }
    if let Ok(tuple) = obj.cast::<PyTuple>() {
        return Ok(tuple.iter().collect());
    }
    if obj.is_instance_of::<PyString>() {
        return Err("expected a sequence, found a string".to_string());
    }
    obj.try_iter()
        .and_then(|it| it.collect::<PyResult<Vec<_>>>())
        .map_err(|_| format!("expected a sequence, found {}", type_name(obj)))
}

/// `e` placed at `place`: `points[2]` + `[1]: bad` is `points[2][1]: bad`.
fn placed(place: &str, e: String) -> String {
    if e.starts_with('[') {
        format!("{place}{e}")
    } else {
        format!("{place}: {e}")
    }
}

fn vec3(obj: &Bound<'_, PyAny>) -> Result<Vec3, String> {
    let xs = items(obj)?;
    if xs.len() != 3 {
        return Err(format!("expected 3 coordinates, found {}", xs.len()));
    }
    let c = |i: usize| exact(&xs[i]).map_err(|e| placed(&format!("[{i}]"), e));
    Ok(Vec3::new(c(0)?, c(1)?, c(2)?))
}

fn vectors(obj: &Bound<'_, PyAny>, what: &str) -> Result<Vec<Vec3>, String> {
    items(obj)
        .map_err(|e| placed(what, e))?
        .iter()
        .enumerate()
        .map(|(i, v)| vec3(v).map_err(|e| placed(&format!("{what}[{i}]"), e)))
        .collect()
}

/// A pyramid's number of sides: an integer (any size, not a bool) from 3 to 64.
fn sides(m: &Bound<'_, PyAny>) -> Result<usize, String> {
    if m.is_instance_of::<PyBool>() || !m.is_instance_of::<PyInt>() {
        return Err(format!("expected an integer, found {}", type_name(m)));
    }
    let n: BigInt = m.extract().map_err(|e: PyErr| e.to_string())?;
    usize::try_from(&n)
        .ok()
        .filter(|m| (3..=64).contains(m))
        .ok_or_else(|| format!("{n} sides; a pyramid needs between 3 and 64"))
}

// ---------------------------------------------------------------------------------------
// Exact results to Python

fn fraction<'py>(py: Python<'py>, q: &Q) -> PyResult<Bound<'py, PyAny>> {
    let r: BigRational = q.as_big_rational().clone();
    r.into_pyobject(py)
}

fn fractions<'py>(py: Python<'py>, qs: &[Q]) -> PyResult<Bound<'py, PyList>> {
    let items = qs
        .iter()
        .map(|q| fraction(py, q))
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, items)
}

fn certificate_dict<'py>(py: Python<'py>, c: &Certificate) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("verdict", c.verdict().name())?;
    match c {
        Certificate::ForceClosure { basis, multipliers } => {
            d.set_item("basis", basis.to_vec())?;
            d.set_item("multipliers", fractions(py, multipliers)?)?;
        }
        Certificate::Marginal {
            equilibrium,
            separating,
        } => {
            d.set_item("equilibrium", fractions(py, equilibrium)?)?;
            d.set_item("separating", fractions(py, separating)?)?;
        }
        Certificate::None { separating } => {
            d.set_item("separating", fractions(py, separating)?)?;
        }
    }
    Ok(d)
}

/// Keys whose string values are text (names, paths, hashes, reasons), never numbers.
const TEXT_KEYS: [&str; 14] = [
    "name",
    "tool",
    "object",
    "object_sha256",
    "format",
    "method",
    "proof",
    "proof_error",
    "claim",
    "reason",
    "undecided",
    "equilibrium",
    "force_closure",
    "status",
];

/// Whether a string is an exact number as the library writes one: `p` or `p/q`.
fn is_exact_text(s: &str) -> bool {
    let digits = |t: &str| !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit());
    let unsigned = s.strip_prefix('-').unwrap_or(s);
    match unsigned.split_once('/') {
        Some((n, d)) => digits(n) && digits(d),
        None => digits(unsigned),
    }
}

/// A JSON value the library wrote, as Python: objects as dicts, lists as lists, exact
/// numbers (strings `p` or `p/q` outside the text fields) as `Fraction`.
fn to_python<'py>(py: Python<'py>, v: &Value, text: bool) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u), _) => u.into_pyobject(py)?.into_any(),
            (_, _, f) => f.unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) if !text && is_exact_text(s) => match Q::parse(s) {
            Ok(q) => fraction(py, &q)?,
            Err(_) => s.into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_python(py, x, text))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, to_python(py, x, TEXT_KEYS.contains(&k.as_str()))?)?;
            }
            d.into_any()
        }
    })
}

/// A Python value (dicts, lists, numbers, strings) as JSON for the library's readers: a
/// float becomes the exact rational it is, as a string (the readers refuse JSON floats,
/// which a JSON parser has rounded; a Python float is exact); a Fraction becomes `"p/q"`.
/// Containers nested deeper than this are refused, as the JSON readers of the command line
/// refuse them (serde_json's recursion limit): a dict that contains itself, or one nested
/// 100,000 deep, would otherwise overflow the stack and crash the interpreter.
const MAX_DEPTH: usize = 128;

fn to_json(obj: &Bound<'_, PyAny>, place: &str) -> Result<Value, String> {
    to_json_within(obj, place, 0)
}

fn to_json_within(obj: &Bound<'_, PyAny>, place: &str, depth: usize) -> Result<Value, String> {
    let at = |e: String| {
        if place.is_empty() {
            e
        } else {
            format!("{place}: {e}")
        }
    };
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(i) = obj.cast::<PyInt>() {
        if let Ok(n) = i.extract::<i64>() {
            return Ok(Value::from(n));
        }
        let n: BigInt = i.extract().map_err(|e: PyErr| at(e.to_string()))?;
        return Ok(Value::String(n.to_string()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(
            s.extract().map_err(|e: PyErr| at(e.to_string()))?,
        ));
    }
    let is_container = obj.cast::<PyDict>().is_ok()
        || obj.cast::<PyList>().is_ok()
        || obj.cast::<PyTuple>().is_ok();
    if is_container && depth >= MAX_DEPTH {
        return Err(at(format!(
            "nested more than {MAX_DEPTH} levels deep (a claims file's JSON may not be)"
        )));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = Map::new();
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| at(format!("a key is not a string: {k}")))?;
            let inner = if place.is_empty() {
                key.clone()
            } else {
                format!("{place}.{key}")
            };
            map.insert(key, to_json_within(&v, &inner, depth + 1)?);
        }
        return Ok(Value::Object(map));
    }
    let is_sequence = obj.cast::<PyList>().is_ok()
        || obj.cast::<PyTuple>().is_ok()
        || (obj.hasattr("dtype").unwrap_or(false)
            && obj
                .getattr("ndim")
                .and_then(|n| n.extract::<usize>())
                .unwrap_or(0)
                > 0);
    if is_sequence {
        let list = items(obj).map_err(at)?;
        return list
            .iter()
            .enumerate()
            .map(|(i, x)| to_json_within(x, &format!("{place}[{i}]"), depth + 1))
            .collect::<Result<Vec<_>, _>>()
            .map(Value::Array);
    }
    if let Ok(path) = obj.call_method0("__fspath__") {
        // As os.fspath: the path is a str (or bytes), never another path-like object.
        return match path.cast::<PyString>() {
            Ok(text) => Ok(Value::String(
                text.extract().map_err(|e: PyErr| at(e.to_string()))?,
            )),
            Err(_) => Err(at(format!(
                "{}.__fspath__() did not return a str",
                type_name(obj)
            ))),
        };
    }
    exact(obj).map(|q| Value::String(q.to_string())).map_err(at)
}

// ---------------------------------------------------------------------------------------
// The functions

/// The contacts of `points` with `normals` (inscribed pyramids) or with explicit
/// `directions` (exactly one of the two).
fn contact_specs(
    points: &Bound<'_, PyAny>,
    normals: Option<&Bound<'_, PyAny>>,
    directions: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<ContactSpec>> {
    let points = vectors(points, "points").map_err(error)?;
    let specs: Vec<ContactSpec> = match (normals, directions) {
        (Some(normals), None) => {
            let normals = vectors(normals, "normals").map_err(error)?;
            if normals.len() != points.len() {
                return Err(error(format!(
                    "{} points but {} normals",
                    points.len(),
                    normals.len()
                )));
            }
            points
                .into_iter()
                .zip(normals)
                .map(|(point, normal)| ContactSpec::Normal { point, normal })
                .collect()
        }
        (None, Some(directions)) => {
            let per_contact = items(directions).map_err(|e| error(format!("directions: {e}")))?;
            if per_contact.len() != points.len() {
                return Err(error(format!(
                    "{} points but {} direction lists",
                    points.len(),
                    per_contact.len()
                )));
            }
            points
                .into_iter()
                .zip(&per_contact)
                .enumerate()
                .map(|(i, (point, d))| {
                    vectors(d, &format!("directions[{i}]"))
                        .map(|edges| ContactSpec::Edges { point, edges })
                })
                .collect::<Result<_, _>>()
                .map_err(error)?
        }
        _ => return Err(error("give exactly one of normals or directions")),
    };
    Ok(specs)
}

/// verdict(points, normals=None, directions=None, mu=None, m=4)
#[pyfunction]
#[pyo3(signature = (points, normals=None, directions=None, mu=None, m=None))]
fn verdict<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: Option<&Bound<'py, PyAny>>,
    directions: Option<&Bound<'py, PyAny>>,
    mu: Option<&Bound<'py, PyAny>>,
    m: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let specs = contact_specs(points, normals, directions)?;
    let mu = mu
        .map(|mu| exact(mu).map_err(|e| error(format!("mu: {e}"))))
        .transpose()?;
    let m = match m {
        None => 4,
        Some(m) => sides(m).map_err(|e| error(format!("m: {e}")))?,
    };
    let (certificate, cones, rank, contacts, wrenches) = guarded(py, move || {
        if let Some(mu) = &mu {
            if !mu.is_positive() {
                return Err(format!("mu is {mu}; the friction coefficient must be > 0"));
            }
        }
        let friction = Friction { mu, cone: m };
        let parsed = build_grasp(&specs, &friction, None).map_err(|e| e.to_string())?;
        let certificate = decide_grasp(&parsed.grasp).map_err(|e| e.to_string())?;
        let cones = parsed.cones.as_ref().map(|c| cone_verdict(&certificate, c));
        let rank = rank_profile(&parsed.grasp.primitive_wrenches()).rank();
        Ok((
            certificate,
            cones,
            rank,
            parsed.grasp.contacts.len(),
            parsed.grasp.wrench_count(),
        ))
    })?;
    let out = PyDict::new(py);
    out.set_item("verdict", certificate.verdict().name())?;
    out.set_item("cones", cones.map(ConeVerdict::name))?;
    out.set_item("contacts", contacts)?;
    out.set_item("wrenches", wrenches)?;
    out.set_item("rank", rank)?;
    out.set_item("certificate", certificate_dict(py, &certificate)?)?;
    Ok(out)
}

/// quality(points, normals=None, directions=None, mu=None, m=4, metric="l1", centre=None,
/// torque_scale=None)
#[pyfunction]
#[pyo3(signature = (points, normals=None, directions=None, mu=None, m=None, metric="l1", centre=None, torque_scale=None))]
#[allow(clippy::too_many_arguments)]
fn quality<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: Option<&Bound<'py, PyAny>>,
    directions: Option<&Bound<'py, PyAny>>,
    mu: Option<&Bound<'py, PyAny>>,
    m: Option<&Bound<'py, PyAny>>,
    metric: &str,
    centre: Option<&Bound<'py, PyAny>>,
    torque_scale: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let specs = contact_specs(points, normals, directions)?;
    let metric = Metric::from_name(metric)
        .ok_or_else(|| error(format!("metric: '{metric}' is not l1 or linf")))?;
    let mu = mu
        .map(|mu| exact(mu).map_err(|e| error(format!("mu: {e}"))))
        .transpose()?;
    let m = match m {
        None => 4,
        Some(m) => sides(m).map_err(|e| error(format!("m: {e}")))?,
    };
    let centre = centre
        .map(|c| vec3(c).map_err(|e| error(format!("centre: {e}"))))
        .transpose()?;
    let torque_scale = torque_scale
        .map(|t| exact(t).map_err(|e| error(format!("torque_scale: {e}"))))
        .transpose()?;
    let (computed, contacts, frame) = guarded(py, move || {
        if let Some(mu) = &mu {
            if !mu.is_positive() {
                return Err(format!("mu is {mu}; the friction coefficient must be > 0"));
            }
        }
        let friction = Friction { mu, cone: m };
        let parsed = build_grasp(&specs, &friction, None).map_err(|e| e.to_string())?;
        let centre = centre.map(|c| c.0.map(Exact));
        let frame = torque_frame(
            parsed.torque_frame,
            centre.as_ref(),
            torque_scale.map(Exact).as_ref(),
        )
        .map_err(|e| e.to_string())?
        .ok_or_else(|| QualityError::NoTorqueFrame.to_string())?;
        let contacts = certify_grasp::quality::force_contacts(&parsed.grasp, &parsed.each_cone)
            .map_err(|e| e.to_string())?;
        let computed = certify_grasp::quality::epsilon(&contacts, &frame, metric)
            .map_err(|e| e.to_string())?;
        Ok((computed, contacts, frame))
    })?;
    let record = QualityRecord::of(&computed, &contacts, &frame);
    let value = serde_json::to_value(&record).map_err(error)?;
    let out = to_python(py, &value, false)?
        .cast_into::<PyDict>()
        .map_err(|_| error("internal error: the quality record is not a dict"))?;
    out.set_item("facets", computed.facets)?;
    match &computed.closest {
        Some(f) => {
            let closest = PyDict::new(py);
            closest.set_item("normal", fractions(py, &f.normal)?)?;
            closest.set_item("supporting", f.supporting.clone())?;
            out.set_item("closest_facet", closest)?;
        }
        None => out.set_item("closest_facet", py.None())?,
    }
    Ok(out)
}

/// decide(claims, base=None): `claims` is a dict shaped as a claims file, or a file's path.
#[pyfunction]
#[pyo3(signature = (claims, base=None))]
fn decide<'py>(
    py: Python<'py>,
    claims: &Bound<'py, PyAny>,
    base: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let input = if claims.is_instance_of::<PyDict>() {
        Ok(to_json(claims, "").map_err(error)?)
    } else {
        Err(claims
            .extract::<PathBuf>()
            .map_err(|_| error("claims: expected a dict or the path of a claims file"))?)
    };
    let report = guarded(py, move || {
        let text = |e: FormatError| e.to_string();
        match input {
            Ok(value) => {
                let base = base.unwrap_or_default();
                if value.get("regions").is_some() {
                    let record: RegionClaimsFileRecord = from_value(value).map_err(text)?;
                    let file = region_claims_of_record(record, &base).map_err(text)?;
                    let judged = oracle::regions::judge_all(&file).map_err(text)?;
                    Ok(oracle::regions::report_json(&file, &judged))
                } else {
                    let record: ClaimsFileRecord = from_value(value).map_err(text)?;
                    let claims = claims_of_record(&record, &base).map_err(text)?;
                    let judged = oracle::grasps::judge(&claims).map_err(text)?;
                    Ok(oracle::grasps::report_json(&judged))
                }
            }
            Err(path) => {
                let in_file = |e: FormatError| e.in_file(&path).to_string();
                let value: Value = from_text(&read_text(&path).map_err(text)?).map_err(in_file)?;
                if value.get("regions").is_some() {
                    let file = read_region_claims_file(&path).map_err(text)?;
                    let judged = oracle::regions::judge_all(&file).map_err(in_file)?;
                    Ok(oracle::regions::report_json(&file, &judged))
                } else {
                    let claims = read_claims_file(&path).map_err(text)?;
                    let judged = oracle::grasps::judge(&claims).map_err(in_file)?;
                    Ok(oracle::grasps::report_json(&judged))
                }
            }
        }
    })?;
    to_python(py, &report, false)
}

/// plan(args): `args` are the command line's after `certify-grasp plan`.
#[pyfunction]
fn plan<'py>(py: Python<'py>, args: Vec<String>) -> PyResult<Bound<'py, PyAny>> {
    let argv = ["certify-grasp".to_string(), "plan".to_string()]
        .into_iter()
        .chain(args);
    let cli = Cli::try_parse_from(argv).map_err(error)?;
    let Command::Plan(args) = cli.command else {
        return Err(error("not a plan command"));
    };
    let result = guarded(py, move || {
        let result = certify_grasp::cli::plan::plan(&args).map_err(|e| e.to_string())?;
        serde_json::to_value(&result).map_err(|e| e.to_string())
    })?;
    to_python(py, &result, false)
}

/// repair(input, output, hull=False): `certify-grasp repair INPUT -o OUTPUT [--hull]`;
/// returns the report file.
#[pyfunction]
#[pyo3(signature = (input, output, hull=false))]
fn repair<'py>(
    py: Python<'py>,
    input: PathBuf,
    output: PathBuf,
    hull: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let report = guarded(py, move || {
        let (_, _, json) = certify_grasp::cli::repair::repair_file_with(&input, &output, hull)
            .map_err(|e| e.to_string())?;
        serde_json::from_slice::<Value>(&json).map_err(|e| e.to_string())
    })?;
    to_python(py, &report, false)
}

/// plan_options(): the long options of `certify-grasp plan` (without `--`), so that the
/// Python `plan` can refuse an unknown keyword as Python does (a TypeError naming it).
#[pyfunction]
fn plan_options() -> Vec<String> {
    use clap::CommandFactory;
    Cli::command()
        .find_subcommand("plan")
        .map(|plan| {
            plan.get_arguments()
                .filter_map(|a| a.get_long().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// check(proof_path, object=None)
#[pyfunction]
#[pyo3(signature = (proof_path, object=None))]
fn check<'py>(
    py: Python<'py>,
    proof_path: PathBuf,
    object: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let outcome = guarded(py, move || {
        match check_file(&proof_path, object.as_deref()) {
            Ok(report) => Ok(Ok(report)),
            Err(CheckError::Rejected(failure)) => Ok(Err(failure.to_string())),
            // Not a proof this checker reads (truncated, not JSON, another version): not
            // verified, with the reason, as a rejected claim is.
            Err(not_a_proof @ CheckError::NotAProof { .. }) => Ok(Err(not_a_proof.to_string())),
            Err(unreadable) => Err(unreadable.to_string()),
        }
    })?;
    let out = PyDict::new(py);
    match outcome {
        Ok(report) => {
            out.set_item("verified", true)?;
            out.set_item("claims", report.claims)?;
            out.set_item("lines", report.lines)?;
            out.set_item("reason", py.None())?;
        }
        Err(reason) => {
            out.set_item("verified", false)?;
            out.set_item("claims", PyList::empty(py))?;
            out.set_item("lines", PyList::empty(py))?;
            out.set_item("reason", reason)?;
        }
    }
    Ok(out)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("CertifyGraspError", m.py().get_type::<CertifyGraspError>())?;
    m.add_function(wrap_pyfunction!(verdict, m)?)?;
    m.add_function(wrap_pyfunction!(quality, m)?)?;
    m.add_function(wrap_pyfunction!(decide, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(plan_options, m)?)?;
    m.add_function(wrap_pyfunction!(repair, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    Ok(())
}
