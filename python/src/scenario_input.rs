//! The `scenario` and `overrides` arguments: a path or TOML text, and dotted keys set
//! before the scenario is validated.

use std::path::{Path, PathBuf};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use swarmsim_core::scenario::{
    Scenario, ScenarioError as CoreScenarioError, ScenarioOverrides, parse_with_sets,
    read_scenario_source,
};

use crate::errors::scenario_error;

/// The name messages give scenario text passed directly instead of a file.
const TEXT_NAME: &str = "<string>";

/// Reads `scenario` (a path, `os.PathLike`, or TOML text), applies `overrides` and
/// validates the result.
pub fn load(
    scenario: &Bound<'_, PyAny>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<Scenario> {
    ScenarioText::read(scenario, overrides)?
        .parse()
        .map_err(|e| scenario_error(&e))
}

/// A scenario's text and overrides before validation, kept to validate again with other
/// override values (a batched environment's seeds) without Python.
#[derive(Clone, Debug)]
pub struct ScenarioText {
    path: PathBuf,
    source: String,
    overrides: Vec<(String, toml::Value)>,
}

impl ScenarioText {
    /// Reads `scenario` (a path, `os.PathLike`, or TOML text) and `overrides`.
    pub fn read(
        scenario: &Bound<'_, PyAny>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let (path, source) = scenario_source(scenario)?;
        let mut pairs = Vec::new();
        if let Some(overrides) = overrides {
            for (key, value) in overrides.iter() {
                let key: String = key.extract().map_err(|_| {
                    PyValueError::new_err(format!("override keys must be strings, got {key}"))
                })?;
                let value = toml_value(&value).map_err(|message| {
                    PyValueError::new_err(format!("override `{key}`: {message}"))
                })?;
                pairs.push((key, value));
            }
        }
        Ok(Self {
            path,
            source,
            overrides: pairs,
        })
    }

    /// The text itself.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Appends `extra` to the text (a table the scenario lacks).
    pub fn append(&mut self, extra: &str) {
        self.source.push_str(extra);
    }

    /// The same scenario with `key` set to `value`: in place of an override of the same
    /// key (as a Python dict would replace it), else after the others.
    pub fn with_override(&self, key: &str, value: toml::Value) -> Self {
        let mut copy = self.clone();
        match copy.overrides.iter_mut().find(|(k, _)| k == key) {
            Some(pair) => pair.1 = value,
            None => copy.overrides.push((key.to_string(), value)),
        }
        copy
    }

    /// Applies the overrides and validates, with the messages `swarmsim run --set` gives.
    pub fn parse(&self) -> Result<Scenario, CoreScenarioError> {
        parse_with_sets(
            &self.path,
            self.source.clone(),
            &self.overrides,
            ScenarioOverrides::default(),
        )
    }
}

/// The scenario's name for messages and its text. A string is a path when a file is
/// there or when it cannot be TOML text (no `=` and no line break).
fn scenario_source(scenario: &Bound<'_, PyAny>) -> PyResult<(PathBuf, String)> {
    let text: String = if scenario.is_instance_of::<PyString>() {
        scenario.extract()?
    } else {
        let os = scenario.py().import("os")?;
        let path: String = os
            .call_method1("fspath", (scenario,))
            .map_err(|_| {
                PyValueError::new_err(
                    "scenario must be a path (str or os.PathLike) or TOML text (str)",
                )
            })?
            .extract()?;
        return read(Path::new(&path));
    };
    let is_file = Path::new(&text).is_file();
    if !is_file && (text.contains('=') || text.contains('\n')) {
        return Ok((PathBuf::from(TEXT_NAME), text));
    }
    read(Path::new(&text))
}

fn read(path: &Path) -> PyResult<(PathBuf, String)> {
    let source = read_scenario_source(path).map_err(|e| scenario_error(&e))?;
    Ok((path.to_path_buf(), source))
}

/// A Python value as a TOML value: bool, int, float, str, and lists, tuples and dicts of
/// them, and numpy arrays and scalars of any float or int dtype (float32 widened to
/// float64 exactly).
fn toml_value(value: &Bound<'_, PyAny>) -> Result<toml::Value, String> {
    if let Ok(b) = value.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if value.is_instance_of::<PyInt>() {
        return value
            .extract::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| format!("integer {value} does not fit in 64 bits"));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(
            value.extract::<f64>().map_err(|e| e.to_string())?,
        ));
    }
    if value.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(
            value.extract().map_err(|e: PyErr| e.to_string())?,
        ));
    }
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let items = value.try_iter().map_err(|e| e.to_string())?;
        return items
            .map(|item| toml_value(&item.map_err(|e| e.to_string())?))
            .collect::<Result<Vec<_>, _>>()
            .map(toml::Value::Array);
    }
    // A numpy array (any float or int dtype, float32 included) is its nested list:
    // `tolist()` widens float32 to Python's float64 exactly.
    if value.hasattr("ndim").unwrap_or(false)
        && value.hasattr("tolist").unwrap_or(false)
        && let Ok(list) = value.call_method0("tolist")
        && !list.hasattr("ndim").unwrap_or(true)
    {
        return toml_value(&list);
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, v) in dict.iter() {
            let k: String = k
                .extract()
                .map_err(|_| format!("table keys must be strings, got {k}"))?;
            table.insert(k, toml_value(&v)?);
        }
        return Ok(toml::Value::Table(table));
    }
    if value.hasattr("__index__").unwrap_or(false)
        && let Ok(i) = value.extract::<i64>()
    {
        return Ok(toml::Value::Integer(i));
    }
    if let Ok(f) = value.extract::<f64>() {
        return Ok(toml::Value::Float(f));
    }
    Err(format!(
        "cannot be written in TOML: {} (use bool, int, float, str, list or dict)",
        value
            .repr()
            .map_or_else(|_| "?".to_string(), |r| r.to_string())
    ))
}
