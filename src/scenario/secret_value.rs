//! Whether a value written in a scenario or campaign file looks like a credential, so
//! that a message about its key (an unknown key in a file passed by mistake) names the
//! key and its position but never prints the value.

/// Parts of key names that hold credentials.
const SECRET_KEY_WORDS: [&str; 9] = [
    "secret",
    "password",
    "passwd",
    "token",
    "credential",
    "private",
    "api_key",
    "apikey",
    "access_key",
];

/// Shortest run of letters and digits taken for a generated key or token.
const TOKEN_LENGTH: usize = 20;

/// Whether `key` (dotted) names a credential, or `written` (the value as written,
/// quotes included) looks like one: a long run of letters, digits and `+/=_-` that
/// mixes letters and digits.
pub fn looks_secret(key: &str, written: &str) -> bool {
    let key = key.to_ascii_lowercase();
    if SECRET_KEY_WORDS.iter().any(|word| key.contains(word)) {
        return true;
    }
    let text = written.trim().trim_matches(['"', '\'']);
    text.len() >= TOKEN_LENGTH
        && text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "+/=_-".contains(c))
        && text.chars().any(|c| c.is_ascii_digit())
        && text.chars().any(|c| c.is_ascii_alphabetic())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn credential_keys_and_token_values_are_secret() {
        assert!(looks_secret("aws_secret_access_key", "\"abc\""));
        assert!(looks_secret("db.Password", "\"x\""));
        assert!(looks_secret("colour", "\"AKIAIOSFODNN7EXAMPLE1234\""));
        assert!(looks_secret(
            "note",
            "\"wJalrXUtnFEMI/K7MDENG/bPxRfiCYEXAMPLEKEY\""
        ));
    }

    #[test]
    fn ordinary_values_are_not() {
        assert!(!looks_secret("colour", "\"red\""));
        assert!(!looks_secret("obstacles[0].height", "2.0"));
        assert!(!looks_secret(
            "description",
            "\"one robot, three obstacles, a second\""
        ));
        assert!(!looks_secret(
            "name",
            "\"a_very_long_scenario_name_without_digits\""
        ));
    }
}
