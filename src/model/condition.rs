//! One `[expect]` condition on a summary value, and whether a measured value meets it.

use std::fmt;

use serde_json::{Value, json};

use super::measured_value::{MeasuredValue, number_text};

/// What an `[expect]` entry asks of one summary key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Condition {
    /// `key = 0` or `key = true`: the measured value equals this exactly.
    Exact(ExactValue),
    /// `key = { min = a, max = b }`, either side optional: `a <= measured <= b`.
    Bound {
        /// Smallest allowed value, inclusive.
        min: Option<f64>,
        /// Largest allowed value, inclusive.
        max: Option<f64>,
    },
    /// `key = { value = v, abs = a }` or `rel = r` (or both):
    /// `|measured - v| <= max(a, r |v|)`, the difference computed in f64.
    Tolerance {
        /// The expected value.
        value: f64,
        /// Absolute tolerance, in the key's unit.
        abs: Option<f64>,
        /// Tolerance relative to `|value|`.
        rel: Option<f64>,
    },
}

/// The value of an exact condition, as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExactValue {
    /// An integer, e.g. a count.
    Integer(i64),
    /// A float.
    Float(f64),
    /// A boolean.
    Bool(bool),
}

impl Condition {
    /// Whether `measured` meets the condition. A missing value, a `null` (never measured)
    /// and NaN fail every condition; infinities fail every bound they exceed.
    pub fn holds(&self, measured: MeasuredValue) -> bool {
        match (*self, measured) {
            (Condition::Exact(ExactValue::Bool(expected)), MeasuredValue::Bool(m)) => m == expected,
            (Condition::Exact(ExactValue::Bool(_)), _) => false,
            (_, MeasuredValue::Number(m)) => self.holds_for_number(m),
            _ => false,
        }
    }

    /// Comparisons are written so that NaN makes each of them false.
    fn holds_for_number(&self, m: f64) -> bool {
        match *self {
            Condition::Exact(ExactValue::Integer(e)) => m == e as f64,
            Condition::Exact(ExactValue::Float(e)) => m == e,
            Condition::Exact(ExactValue::Bool(_)) => false,
            Condition::Bound { min, max } => {
                min.is_none_or(|lo| m >= lo) && max.is_none_or(|hi| m <= hi) && !m.is_nan()
            }
            Condition::Tolerance { value, abs, rel } => {
                (m - value).abs() <= allowance(value, abs, rel)
            }
        }
    }

    /// The condition as `summary.json` and JUnit report it: the same shape as in the
    /// scenario file.
    pub fn expected_json(&self) -> Value {
        match *self {
            Condition::Exact(ExactValue::Integer(v)) => json!(v),
            Condition::Exact(ExactValue::Float(v)) => json!(v),
            Condition::Exact(ExactValue::Bool(v)) => json!(v),
            Condition::Bound { min, max } => {
                let mut object = serde_json::Map::new();
                if let Some(min) = min {
                    object.insert("min".into(), json!(min));
                }
                if let Some(max) = max {
                    object.insert("max".into(), json!(max));
                }
                Value::Object(object)
            }
            Condition::Tolerance { value, abs, rel } => {
                let mut object = serde_json::Map::new();
                object.insert("value".into(), json!(value));
                if let Some(abs) = abs {
                    object.insert("abs".into(), json!(abs));
                }
                if let Some(rel) = rel {
                    object.insert("rel".into(), json!(rel));
                }
                Value::Object(object)
            }
        }
    }
}

/// The largest allowed distance from `value`.
fn allowance(value: f64, abs: Option<f64>, rel: Option<f64>) -> f64 {
    abs.unwrap_or(0.0).max(rel.unwrap_or(0.0) * value.abs())
}

impl fmt::Display for ExactValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExactValue::Integer(v) => write!(f, "{v}"),
            ExactValue::Float(v) => write!(f, "{v:?}"),
            ExactValue::Bool(v) => write!(f, "{v}"),
        }
    }
}

/// Reads as the test: `= 0`, `>= 0.04`, `in [0.1, 0.2]`, `= 1.5 ± 0.001`.
impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = |v: f64| number_text(v);
        match *self {
            Condition::Exact(v) => write!(f, "= {v}"),
            Condition::Bound {
                min: Some(lo),
                max: Some(hi),
            } => write!(f, "in [{}, {}]", n(lo), n(hi)),
            Condition::Bound { min: Some(lo), .. } => write!(f, ">= {}", n(lo)),
            Condition::Bound { max: Some(hi), .. } => write!(f, "<= {}", n(hi)),
            Condition::Bound { .. } => write!(f, "any value"),
            Condition::Tolerance { value, abs, rel } => {
                write!(f, "= {} ± ", n(value))?;
                match (abs, rel) {
                    (Some(a), None) => write!(f, "{}", n(a)),
                    (None, Some(r)) => write!(f, "{} × |{}|", n(r), n(value)),
                    _ => write!(f, "{}", n(allowance(value, abs, rel))),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(v: f64) -> MeasuredValue {
        MeasuredValue::Number(v)
    }

    #[test]
    fn exact_values_match_only_themselves() {
        let zero = Condition::Exact(ExactValue::Integer(0));
        assert!(zero.holds(number(0.0)));
        assert!(zero.holds(number(-0.0)));
        assert!(!zero.holds(number(1.0)));
        assert!(!zero.holds(number(f64::MIN_POSITIVE)));
        let float = Condition::Exact(ExactValue::Float(0.1));
        assert!(float.holds(number(0.1)));
        assert!(!float.holds(number(0.1 + f64::EPSILON)));
        let yes = Condition::Exact(ExactValue::Bool(true));
        assert!(yes.holds(MeasuredValue::Bool(true)));
        assert!(!yes.holds(MeasuredValue::Bool(false)));
        assert!(!yes.holds(number(1.0)));
        assert!(!zero.holds(MeasuredValue::Bool(false)));
    }

    #[test]
    fn bounds_are_inclusive_at_both_ends() {
        let bound = Condition::Bound {
            min: Some(0.04),
            max: Some(2.0),
        };
        assert!(bound.holds(number(0.04)));
        assert!(bound.holds(number(2.0)));
        assert!(bound.holds(number(1.0)));
        assert!(!bound.holds(number(0.04f64.next_down())));
        assert!(!bound.holds(number(2.0f64.next_up())));
        let at_most = Condition::Bound {
            min: None,
            max: Some(2.0),
        };
        assert!(at_most.holds(number(f64::NEG_INFINITY)));
        assert!(!at_most.holds(number(f64::INFINITY)));
        let at_least = Condition::Bound {
            min: Some(0.0),
            max: None,
        };
        assert!(at_least.holds(number(f64::INFINITY)));
    }

    #[test]
    fn abs_tolerance_holds_exactly_at_its_boundary_and_not_one_ulp_beyond() {
        let c = Condition::Tolerance {
            value: 2.0,
            abs: Some(0.5),
            rel: None,
        };
        // Within a factor 2 of `value` the difference is exact (Sterbenz), so one ulp
        // beyond the boundary is beyond it.
        assert!(c.holds(number(2.5)));
        assert!(c.holds(number(1.5)));
        assert!(!c.holds(number(2.5f64.next_up())));
        assert!(!c.holds(number(1.5f64.next_down())));
        let zero = Condition::Tolerance {
            value: 0.0,
            abs: Some(0.0),
            rel: None,
        };
        assert!(zero.holds(number(0.0)));
        assert!(!zero.holds(number(f64::from_bits(1))));
    }

    #[test]
    fn rel_tolerance_scales_with_the_expected_value() {
        let c = Condition::Tolerance {
            value: 4.0,
            abs: None,
            rel: Some(0.25),
        };
        assert!(c.holds(number(5.0)));
        assert!(c.holds(number(3.0)));
        assert!(!c.holds(number(5.0f64.next_up())));
        assert!(!c.holds(number(3.0f64.next_down())));
        let negative = Condition::Tolerance {
            value: -4.0,
            abs: None,
            rel: Some(0.25),
        };
        assert!(negative.holds(number(-5.0)));
        assert!(!negative.holds(number((-5.0f64).next_down())));
        // Relative to zero nothing but zero is close.
        let zero = Condition::Tolerance {
            value: 0.0,
            abs: None,
            rel: Some(0.5),
        };
        assert!(zero.holds(number(0.0)));
        assert!(!zero.holds(number(1e-300)));
        // With both, the larger allowance wins.
        let both = Condition::Tolerance {
            value: 4.0,
            abs: Some(2.0),
            rel: Some(0.25),
        };
        assert!(both.holds(number(6.0)));
        assert!(!both.holds(number(6.0f64.next_up())));
    }

    #[test]
    fn nan_null_and_missing_fail_every_form() {
        let forms = [
            Condition::Exact(ExactValue::Float(f64::NAN)),
            Condition::Exact(ExactValue::Integer(0)),
            Condition::Bound {
                min: Some(0.0),
                max: None,
            },
            Condition::Bound {
                min: None,
                max: Some(0.0),
            },
            Condition::Bound {
                min: Some(f64::NEG_INFINITY),
                max: Some(f64::INFINITY),
            },
            Condition::Tolerance {
                value: 0.0,
                abs: Some(f64::INFINITY),
                rel: None,
            },
            Condition::Tolerance {
                value: 1.0,
                abs: None,
                rel: Some(1e300),
            },
        ];
        for c in forms {
            assert!(!c.holds(number(f64::NAN)), "{c} held for NaN");
            assert!(!c.holds(MeasuredValue::Null), "{c} held for null");
            assert!(
                !c.holds(MeasuredValue::Missing),
                "{c} held for a missing key"
            );
        }
    }

    #[test]
    fn reads_like_the_test_it_is() {
        let c = Condition::Bound {
            min: Some(0.04),
            max: None,
        };
        assert_eq!(c.to_string(), ">= 0.04");
        assert_eq!(
            Condition::Tolerance {
                value: 0.0,
                abs: Some(1e-3),
                rel: None
            }
            .to_string(),
            "= 0 ± 0.001"
        );
        assert_eq!(Condition::Exact(ExactValue::Integer(2)).to_string(), "= 2");
    }
}
