//! `swarmsim test --junit`: the report is parsed as XML and checked for the structure CI
//! systems need (`testsuites` > `testsuite` > `testcase` > `failure` | `error`, with
//! their counting attributes), not compared as text.

use std::collections::BTreeMap;

use quick_xml::Reader;
use quick_xml::events::Event;

use crate::common;
use crate::expect_cli::{SCENARIO, write};

/// One parsed `<testcase>`.
#[derive(Debug, Default)]
pub struct JunitCase {
    pub name: String,
    pub classname: String,
    pub time: f64,
    /// `message` of each `<failure>`.
    pub failures: Vec<String>,
    pub error: bool,
}

/// The parts of a report the tests check.
#[derive(Debug, Default)]
pub struct JunitReport {
    pub tests: usize,
    pub failures: usize,
    pub errors: usize,
    pub cases: Vec<JunitCase>,
}

fn attributes(e: &quick_xml::events::BytesStart<'_>) -> BTreeMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("well-formed attribute");
            (
                String::from_utf8(a.key.as_ref().to_vec()).expect("utf-8 name"),
                a.unescape_value().expect("escaped value").into_owned(),
            )
        })
        .collect()
}

fn number<T: std::str::FromStr>(attrs: &BTreeMap<String, String>, name: &str, element: &str) -> T {
    attrs
        .get(name)
        .unwrap_or_else(|| panic!("<{element}> lacks `{name}`: {attrs:?}"))
        .parse()
        .unwrap_or_else(|_| panic!("<{element}> `{name}` is not a number: {attrs:?}"))
}

/// Parses a JUnit report, asserting the nesting and required attributes on the way:
/// one `testsuites` root whose counts equal its `testsuite`'s, `testcase`s only inside a
/// `testsuite`, `failure`/`error` only inside a `testcase`.
pub fn parse_junit(xml: &str) -> JunitReport {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut report = JunitReport::default();
    let mut root_counts = None;
    let mut suite_counts = None;
    loop {
        let event = reader.read_event().expect("well-formed XML");
        let (element, attrs, empty) = match &event {
            Event::Start(e) => (e.name().as_ref().to_vec(), attributes(e), false),
            Event::Empty(e) => (e.name().as_ref().to_vec(), attributes(e), true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let element = String::from_utf8(element).expect("utf-8 element");
        let parent = stack.last().map(String::as_str);
        let counts = |attrs: &BTreeMap<String, String>, el: &str| -> (usize, usize, usize) {
            let _: f64 = number(attrs, "time", el);
            (
                number(attrs, "tests", el),
                number(attrs, "failures", el),
                number(attrs, "errors", el),
            )
        };
        match element.as_str() {
            "testsuites" => {
                assert_eq!(parent, None, "testsuites is the root");
                root_counts = Some(counts(&attrs, "testsuites"));
            }
            "testsuite" => {
                assert_eq!(parent, Some("testsuites"));
                assert!(attrs.contains_key("name"), "{attrs:?}");
                suite_counts = Some(counts(&attrs, "testsuite"));
            }
            "testcase" => {
                assert_eq!(parent, Some("testsuite"));
                report.cases.push(JunitCase {
                    name: attrs.get("name").expect("testcase name").clone(),
                    classname: attrs.get("classname").expect("testcase classname").clone(),
                    time: number(&attrs, "time", "testcase"),
                    ..JunitCase::default()
                });
            }
            "failure" | "error" => {
                assert_eq!(parent, Some("testcase"), "<{element}> outside a testcase");
                let case = report.cases.last_mut().expect("inside a testcase");
                let message = attrs.get("message").expect("message").clone();
                assert!(attrs.contains_key("type"), "{attrs:?}");
                if element == "failure" {
                    case.failures.push(message);
                } else {
                    case.error = true;
                }
            }
            "system-out" => assert_eq!(parent, Some("testcase")),
            other => panic!("unexpected element <{other}>"),
        }
        if !empty {
            stack.push(element);
        }
    }
    assert!(stack.is_empty(), "unclosed elements: {stack:?}");
    let root = root_counts.expect("a testsuites root");
    assert_eq!(Some(root), suite_counts, "root and suite counts agree");
    (report.tests, report.failures, report.errors) = root;
    assert_eq!(
        report.tests,
        report.cases.len(),
        "tests counts the testcases"
    );
    let failing = report
        .cases
        .iter()
        .filter(|c| !c.failures.is_empty() && !c.error)
        .count();
    let erroring = report.cases.iter().filter(|c| c.error).count();
    assert_eq!((report.failures, report.errors), (failing, erroring));
    report
}

#[test]
fn junit_report_has_one_testcase_per_scenario_and_one_failure_per_failed_condition() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(
        dir.path(),
        "pass.toml",
        &SCENARIO.replace("NAME", "passes").replace(
            "EXPECT",
            "\"collisions.robot_obstacle\" = 0\nconverged = 1\n",
        ),
    );
    write(
        dir.path(),
        "nested/fail.toml",
        &SCENARIO.replace("NAME", "fails").replace(
            "EXPECT",
            "\"collisions.robot_obstacle\" = 0\nconverged = 0\nmin_gap = { min = 5.0 }\nsteps = { value = 10, rel = 0.5 }\n",
        ),
    );
    write(
        dir.path(),
        "broken.toml",
        &SCENARIO
            .replace("NAME", "broken")
            .replace("radius = 0.5", "radius = -0.5")
            .replace("EXPECT", "converged = 1\n"),
    );
    let junit = dir.path().join("report.xml");
    let (ok, stdout, _) = common::swarmsim(&[
        "test",
        dir.path().to_str().expect("utf-8"),
        "--junit",
        junit.to_str().expect("utf-8"),
    ]);
    assert!(!ok, "{stdout}");
    let report = parse_junit(&std::fs::read_to_string(&junit).expect("report written"));
    assert_eq!((report.tests, report.failures, report.errors), (3, 1, 1));
    let case = |name: &str| {
        report
            .cases
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("no testcase {name}: {report:?}"))
    };
    assert!(case("passes").failures.is_empty() && !case("passes").error);
    let fails = case("fails");
    assert_eq!(fails.failures.len(), 3, "{fails:?}");
    for key in ["`converged`", "`min_gap`", "`steps`"] {
        assert!(
            fails.failures.iter().any(|m| m.starts_with(key)),
            "{key} in {:?}",
            fails.failures
        );
    }
    assert!(fails.classname.ends_with("nested.fail"), "{fails:?}");
    assert!(fails.time >= 0.0);
    assert!(case("broken").error);
}
