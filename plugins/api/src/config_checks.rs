//! Value checks shared by plugin configurations, with errors naming the key and value.

use crate::PluginConfigError;

/// `value` if it is finite and greater than zero, else an error about `key`.
pub fn positive(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(PluginConfigError::new(
            key,
            format!("{value} is not allowed: must be a finite number greater than zero"),
        ))
    }
}

/// `value` if it is finite and zero or more, else an error about `key`.
pub fn non_negative(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(PluginConfigError::new(
            key,
            format!("{value} is not allowed: must be a finite number, zero or more"),
        ))
    }
}
