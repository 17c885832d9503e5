//! The JUnit XML report of `swarmsim test`, the format CI systems (GitHub Actions,
//! GitLab, Jenkins) read: one `<testcase>` per scenario, one `<failure>` per failed
//! condition, an `<error>` for a scenario that could not be loaded or run.

use std::io;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};

use super::scenario_test::{ScenarioTest, TestOutcome};

/// The report for `tests`, in the order given, as one `<testsuite>` named `suite`.
pub fn junit_xml(suite: &str, tests: &[ScenarioTest]) -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_report(&mut writer, suite, tests).expect("writing into memory does not fail");
    let xml = String::from_utf8(writer.into_inner()).expect("the report is UTF-8");
    // The markup holds no such character, so whatever is found came from a name, path
    // or message, where the escape text reads the same to a person.
    if xml.chars().any(not_xml) {
        xml.chars()
            .map(|c| {
                if not_xml(c) {
                    c.escape_debug().to_string()
                } else {
                    c.to_string()
                }
            })
            .collect()
    } else {
        xml
    }
}

/// A character XML 1.0 cannot hold, not even as a character reference: control
/// characters other than tab, newline and carriage return, and U+FFFE, U+FFFF.
fn not_xml(c: char) -> bool {
    (c < '\u{20}' && !matches!(c, '\t' | '\n' | '\r')) || matches!(c, '\u{fffe}' | '\u{ffff}')
}

fn write_report(
    writer: &mut Writer<Vec<u8>>,
    suite: &str,
    tests: &[ScenarioTest],
) -> io::Result<()> {
    let total = tests.len().to_string();
    let errors = tests
        .iter()
        .filter(|t| matches!(t.outcome, TestOutcome::Error(_)))
        .count();
    let failures = tests
        .iter()
        .filter(|t| !t.passed() && !matches!(t.outcome, TestOutcome::Error(_)))
        .count();
    let time = format!("{:.3}", tests.iter().map(|t| t.wall_time_s).sum::<f64>());
    let (failures, errors) = (failures.to_string(), errors.to_string());
    let counts = [
        ("tests", total.as_str()),
        ("failures", failures.as_str()),
        ("errors", errors.as_str()),
        ("time", time.as_str()),
    ];
    writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    writer.write_event(Event::Start(
        BytesStart::new("testsuites")
            .with_attributes([("name", suite)])
            .with_attributes(counts),
    ))?;
    writer.write_event(Event::Start(
        BytesStart::new("testsuite")
            .with_attributes([("name", suite)])
            .with_attributes(counts)
            .with_attributes([("skipped", "0")]),
    ))?;
    for test in tests {
        write_case(writer, test)?;
    }
    writer.write_event(Event::End(BytesEnd::new("testsuite")))?;
    writer.write_event(Event::End(BytesEnd::new("testsuites")))?;
    Ok(())
}

fn write_case(writer: &mut Writer<Vec<u8>>, test: &ScenarioTest) -> io::Result<()> {
    let file = test.path.display().to_string();
    // Dotted like a class path, so CI groups scenarios by directory.
    let classname = test
        .path
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .filter(|c| c != "." && c != "/")
        .collect::<Vec<_>>()
        .join(".");
    let time = format!("{:.3}", test.wall_time_s);
    writer.write_event(Event::Start(BytesStart::new("testcase").with_attributes([
        ("name", test.name.as_str()),
        ("classname", classname.as_str()),
        ("file", file.as_str()),
        ("time", time.as_str()),
    ])))?;
    match &test.outcome {
        TestOutcome::Error(message) => {
            writer.write_event(Event::Start(BytesStart::new("error").with_attributes([
                ("message", message.as_str()),
                ("type", "scenario-error"),
            ])))?;
            writer.write_event(Event::Text(BytesText::new(message)))?;
            writer.write_event(Event::End(BytesEnd::new("error")))?;
        }
        TestOutcome::Ran { outcomes, .. } => {
            for o in outcomes.iter().filter(|o| !o.pass) {
                let message = format!(
                    "`{}` {}: measured {}",
                    o.key,
                    o.condition,
                    o.measured_text()
                );
                let detail = format!(
                    "key: {}\ncondition: {}\nexpected: {}\nmeasured: {}\nscenario: {file}",
                    o.key, o.condition, o.expected, o.measured
                );
                writer.write_event(Event::Start(
                    BytesStart::new("failure")
                        .with_attributes([("message", message.as_str()), ("type", "expectation")]),
                ))?;
                writer.write_event(Event::Text(BytesText::new(&detail)))?;
                writer.write_event(Event::End(BytesEnd::new("failure")))?;
            }
            let passed: Vec<String> = outcomes
                .iter()
                .map(|o| {
                    format!(
                        "{} `{}` {}: measured {}",
                        if o.pass { "pass" } else { "FAIL" },
                        o.key,
                        o.condition,
                        o.measured_text()
                    )
                })
                .collect();
            writer.write_event(Event::Start(BytesStart::new("system-out")))?;
            writer.write_event(Event::Text(BytesText::new(&passed.join("\n"))))?;
            writer.write_event(Event::End(BytesEnd::new("system-out")))?;
        }
    }
    writer.write_event(Event::End(BytesEnd::new("testcase")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_paths_and_messages_with_any_characters_give_well_formed_xml() {
        let odd = "a<b>&\"c'\u{1b}[31m\u{7}\0\u{fffe}";
        let tests = [ScenarioTest {
            path: format!("dir/{odd}.toml").into(),
            name: odd.to_string(),
            wall_time_s: 0.5,
            outcome: TestOutcome::Error(format!("cannot read {odd}")),
        }];
        let xml = junit_xml(odd, &tests);
        assert!(!xml.chars().any(not_xml), "{xml:?}");
        let mut reader = quick_xml::Reader::from_str(&xml);
        let mut names = Vec::new();
        loop {
            match reader.read_event().expect("well-formed XML") {
                quick_xml::events::Event::Eof => break,
                quick_xml::events::Event::Start(e) => {
                    for a in e.attributes() {
                        let a = a.expect("a well-formed attribute");
                        if a.key.as_ref() == b"name" {
                            names.push(String::from_utf8(a.value.into_owned()).expect("UTF-8"));
                        }
                    }
                }
                _ => {}
            }
        }
        assert_eq!(names.len(), 3, "{xml}");
        assert!(names[2].starts_with("a&lt;b&gt;&amp;"), "{names:?}");
        assert!(names[2].contains("\\u{1b}[31m\\u{7}\\0"), "{names:?}");
    }
}
