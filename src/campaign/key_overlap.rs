//! Whether two dotted scenario keys name the same place or one contains the other,
//! whichever index syntax each uses (`obstacles[1].center` is `obstacles.1.center`).

/// The key with `name[N]` written as `name.N`.
pub(crate) fn normal_key(key: &str) -> String {
    key.replace('[', ".").replace(']', "")
}

/// Whether `a` and `b` are the same key, or one is a table or list holding the other.
pub(crate) fn keys_overlap(a: &str, b: &str) -> bool {
    let (a, b) = (normal_key(a), normal_key(b));
    a == b || a.starts_with(&format!("{b}.")) || b.starts_with(&format!("{a}."))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_place_or_nested_whatever_the_index_syntax() {
        assert!(keys_overlap("obstacles[1].center", "obstacles.1.center"));
        assert!(keys_overlap("obstacles.1", "obstacles[1].center.0"));
        assert!(!keys_overlap("controller.p", "controller.p_max"));
        assert!(!keys_overlap("obstacles.1", "obstacles.10"));
    }
}
