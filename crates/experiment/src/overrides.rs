//! `key=value` overrides of an experiment file (issue 12, `fuzzymap sweep --vary`): each one
//! sets one key of the TOML text, then the text is validated as usual ([`crate::parse`]).
//!
//! | Key form | Meaning |
//! |---|---|
//! | `plant.mass_scale` | the scalar key `mass_scale` of `[plant]` |
//! | `controllers.mbt.kp` | a key of an inline table |
//! | `plant.coulomb_nm` | an array key given a scalar: every element takes the value |
//! | `plant.coulomb_nm[1]` | one element (0-based) of an array key |
//!
//! A key of `[arm]`, `[controllers]`, `[simulation]` or `[plant]` that the schema does not
//! know is an error naming the key and the table's known keys (read from the schema's serde
//! shapes, so a key added there is known here too). An array key missing from the file takes
//! its two-element form when the scalar is refused by the schema; `key[i]` needs the array in
//! the file.

use fuzzymap_real::Num;
use serde::de::{self, Deserialize, Deserializer, Visitor};
use toml::{Table, Value};

use crate::error::{ExperimentError, Result};
use crate::load::TrajectoryCheck;
use crate::raw::{RawArm, RawControllers, RawExperiment, RawGains, RawPlant, RawSimulation};

/// A value an override sets.
#[derive(Debug, Clone, PartialEq)]
pub enum OverrideValue {
    /// A real number (continuous distributions).
    Float(f64),
    /// An integer (run indices, counts, seeds).
    Int(i64),
    /// A string (`coulomb_model = "sign"`).
    Text(String),
}

impl OverrideValue {
    /// Reads a value written on a command line: an integer, a real number, else text.
    pub fn from_text(text: &str) -> Self {
        if let Ok(i) = text.parse::<i64>() {
            OverrideValue::Int(i)
        } else if let Ok(f) = text.parse::<f64>() {
            OverrideValue::Float(f)
        } else {
            OverrideValue::Text(text.to_owned())
        }
    }

    fn to_toml(&self) -> Value {
        match self {
            OverrideValue::Float(f) => Value::Float(*f),
            OverrideValue::Int(i) => Value::Integer(*i),
            OverrideValue::Text(s) => Value::String(s.clone()),
        }
    }
}

impl core::fmt::Display for OverrideValue {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            OverrideValue::Float(v) => write!(f, "{}", Num(*v)),
            OverrideValue::Int(v) => write!(f, "{v}"),
            OverrideValue::Text(s) => f.write_str(s),
        }
    }
}

/// One `key=value` override.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Dotted key path, optionally ending in `[index]` (`plant.coulomb_nm[1]`).
    pub key: String,
    /// The value.
    pub value: OverrideValue,
}

/// The field names of a serde struct (what `deny_unknown_fields` accepts): a deserializer
/// that records the `fields` serde passes to `deserialize_struct` and stops.
struct FieldNames(&'static [&'static str]);

#[derive(Debug)]
struct Stop(&'static [&'static str]);

impl core::fmt::Display for Stop {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("field names")
    }
}
impl std::error::Error for Stop {}
impl de::Error for Stop {
    fn custom<T: core::fmt::Display>(_: T) -> Self {
        Stop(&[])
    }
}

impl<'de> Deserializer<'de> for FieldNames {
    type Error = Stop;
    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> core::result::Result<V::Value, Stop> {
        Err(Stop(self.0))
    }
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        fields: &'static [&'static str],
        _: V,
    ) -> core::result::Result<V::Value, Stop> {
        Err(Stop(fields))
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
        ignored_any
    }
}

fn fields_of<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    match T::deserialize(FieldNames(&[])) {
        Err(Stop(f)) => f,
        Ok(_) => &[],
    }
}

/// The keys the schema accepts in the table at `path` (`["plant"]`, `["controllers", "mbt"]`),
/// `None` where the schema is not a plain table (`[trajectory]`, `[mapping]`: their keys are
/// checked when the text is parsed).
pub fn known_keys(path: &[&str]) -> Option<&'static [&'static str]> {
    match path {
        [] => Some(fields_of::<RawExperiment>()),
        ["arm"] => Some(fields_of::<RawArm>()),
        ["controllers"] => Some(fields_of::<RawControllers>()),
        ["controllers", "pd" | "mbt" | "fmt" | "full"] => Some(fields_of::<RawGains>()),
        ["simulation"] => Some(fields_of::<RawSimulation>()),
        ["plant"] => Some(fields_of::<RawPlant>()),
        _ => None,
    }
}

/// Splits `plant.coulomb_nm[1]` into (["plant", "coulomb_nm"], Some(1)).
fn split_key(key: &str) -> Result<(Vec<&str>, Option<usize>)> {
    let bad = |what: &str| ExperimentError::invalid(key, key, what);
    let (path, index) = match key.strip_suffix(']').and_then(|k| k.split_once('[')) {
        Some((p, i)) => {
            let i = i
                .parse::<usize>()
                .map_err(|_| bad("an element index `[0]`, `[1]`, … after an array key"))?;
            (p, Some(i))
        }
        None => (key, None),
    };
    let parts: Vec<&str> = path.split('.').collect();
    if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
        return Err(bad("a dotted key `table.key` (e.g. `plant.mass_scale`)"));
    }
    Ok((parts, index))
}

fn check_known(path: &[&str], name: &str, full_key: &str) -> Result<()> {
    if let Some(known) = known_keys(path) {
        if !known.contains(&name) {
            let table = if path.is_empty() {
                "the file".to_owned()
            } else {
                format!("[{}]", path.join("."))
            };
            return Err(ExperimentError::invalid(
                full_key,
                format!("unknown key `{name}`"),
                format!("a key of {table}: {}", known.join(", ")),
            ));
        }
    }
    Ok(())
}

/// The table at `path` in `root`, created where absent.
fn table_at<'a>(root: &'a mut Table, path: &[&str], full_key: &str) -> Result<&'a mut Table> {
    let mut t = root;
    for (depth, name) in path.iter().enumerate() {
        check_known(&path[..depth], name, full_key)?;
        let entry = t
            .entry((*name).to_owned())
            .or_insert_with(|| Value::Table(Table::new()));
        t = entry.as_table_mut().ok_or_else(|| {
            ExperimentError::invalid(
                full_key,
                format!("`{}` is not a table", path[..=depth].join(".")),
                "a key inside a table",
            )
        })?;
    }
    Ok(t)
}

/// Whether the schema accepts `value` at `key` of the table `path`, judged by deserialising
/// that table alone (so an array key missing from the file is recognised).
fn schema_accepts(path: &[&str], key: &str, value: &Value) -> bool {
    let mut t = Table::new();
    t.insert(key.to_owned(), value.clone());
    let v = Value::Table(t);
    match path {
        ["arm"] => v.try_into::<RawArm>().is_ok(),
        ["simulation"] => v.try_into::<RawSimulation>().is_ok(),
        ["plant"] => v.try_into::<RawPlant>().is_ok(),
        _ => true,
    }
}

/// Sets one override in the parsed TOML `root`.
fn set(root: &mut Table, o: &Override) -> Result<()> {
    let (parts, index) = split_key(&o.key)?;
    let (name, path) = parts
        .split_last()
        .ok_or_else(|| ExperimentError::invalid(&o.key, &o.key, "a dotted key"))?;
    let table = table_at(root, path, &o.key)?;
    check_known(path, name, &o.key)?;
    let scalar = o.value.to_toml();
    match (index, table.get_mut(*name)) {
        (Some(i), Some(Value::Array(a))) => {
            let len = a.len();
            let slot = a.get_mut(i).ok_or_else(|| {
                ExperimentError::invalid(
                    &o.key,
                    i,
                    format!("an index below the array's length {len}"),
                )
            })?;
            *slot = scalar;
        }
        (Some(_), _) => {
            return Err(ExperimentError::invalid(
                &o.key,
                &o.value,
                format!(
                    "an array `{}` in the experiment file to index (give it there, or vary the \
                     whole key)",
                    parts.join(".")
                ),
            ))
        }
        (None, Some(Value::Array(a))) => a.iter_mut().for_each(|x| *x = scalar.clone()),
        (None, _) => {
            let pair = Value::Array(vec![scalar.clone(), scalar.clone()]);
            let value = if !schema_accepts(path, name, &scalar) && schema_accepts(path, name, &pair)
            {
                pair
            } else {
                scalar
            };
            table.insert((*name).to_owned(), value);
        }
    }
    Ok(())
}

/// The experiment text `text` with `overrides` applied, in order (a later one wins).
///
/// # Errors
/// A TOML syntax error in `text`; [`ExperimentError::Invalid`] for a malformed or unknown key
/// (naming the key, and the known keys of its table), a bad index, or a key that is not in a
/// table.
///
/// # Example
/// ```
/// use fuzzymap_experiment::{apply_overrides, Override, OverrideValue};
/// let o = Override { key: "plant.mass_scale".into(), value: OverrideValue::Float(1.2) };
/// let text = apply_overrides(fuzzymap_experiment::PAPER_TOML, &[o])?;
/// assert!(text.contains("mass_scale = 1.2"));
/// # Ok::<(), fuzzymap_experiment::ExperimentError>(())
/// ```
pub fn apply_overrides(text: &str, overrides: &[Override]) -> Result<String> {
    let mut root: Table = toml::from_str(text).map_err(|e| {
        let (key, line, column) = match crate::tomlerr::locate(&e, text) {
            Some((key, line, column)) => {
                ((!key.is_empty()).then_some(key), Some(line), Some(column))
            }
            None => (None, None, None),
        };
        ExperimentError::Toml {
            message: crate::tomlerr::describe(&e, text),
            key,
            line,
            column,
        }
    })?;
    for o in overrides {
        set(&mut root, o)?;
    }
    toml::to_string(&root).map_err(|e| ExperimentError::Toml {
        message: e.to_string(),
        key: None,
        line: None,
        column: None,
    })
}

/// The sections whose keys [`fuzzymap_sim::check_trajectory`]'s verdict cannot depend on:
/// the plant's non-idealities (its lengths are `[arm]`'s), the gains and the maps.
const TRAJECTORY_FREE_SECTIONS: [&str; 3] = ["plant.", "controllers.", "mapping."];

/// Whether no override can change the trajectory's samples or their check: every key is one
/// of `[plant]`, `[controllers]` or `[mapping]` (not the trajectory, the control rate, the run
/// length, the singularity margin or the arm's lengths). A sweep run for which this holds
/// shares the unvaried experiment's trajectory check ([`parse_varied`]) and samples
/// (`fuzzymap_sim::Simulator::run_on`).
pub fn trajectory_unvaried(overrides: &[Override]) -> bool {
    overrides.iter().all(|o| {
        TRAJECTORY_FREE_SECTIONS
            .iter()
            .any(|s| o.key.starts_with(s))
    })
}

/// [`parse_with_overrides`] for one run of a sweep over an experiment that [`crate::parse`]
/// has accepted unvaried: when no override touches a key the trajectory check depends on (only
/// keys of `[plant]`, `[controllers]` and `[mapping]`), the loader does not sample the
/// trajectory again (20,001 evaluations of Eq. 19, ~1 ms, about 7 % of a run; issue 12), since
/// the check's verdict is the unvaried experiment's. The run's reference sampling
/// (`fuzzymap_sim::Simulator::run`) checks every sample it uses all the same.
///
/// # Errors
/// Those of [`parse_with_overrides`]; with a trajectory the unvaried experiment did not have,
/// those of its check too.
pub fn parse_varied(
    text: &str,
    source: &str,
    base: Option<&std::path::Path>,
    overrides: &[Override],
) -> Result<crate::Experiment> {
    let check = if trajectory_unvaried(overrides) {
        TrajectoryCheck::Known
    } else {
        TrajectoryCheck::Sample
    };
    parse_overridden(text, source, base, overrides, check)
}

/// [`apply_overrides`], then the loader with the trajectory check as `check` says.
fn parse_overridden(
    text: &str,
    source: &str,
    base: Option<&std::path::Path>,
    overrides: &[Override],
    check: TrajectoryCheck,
) -> Result<crate::Experiment> {
    let text = apply_overrides(text, overrides).map_err(|cause| ExperimentError::InFile {
        file: source.to_owned(),
        cause: Box::new(cause),
    })?;
    crate::load::parse_checking(&text, source, base, check)
}

/// [`apply_overrides`] then [`crate::parse`]: the validated experiment with the overrides.
///
/// # Errors
/// Those of [`apply_overrides`] and of [`crate::parse`] (an override's value outside what its
/// key accepts names the key, the value and what was expected).
pub fn parse_with_overrides(
    text: &str,
    source: &str,
    base: Option<&std::path::Path>,
    overrides: &[Override],
) -> Result<crate::Experiment> {
    parse_overridden(text, source, base, overrides, TrajectoryCheck::Sample)
}
