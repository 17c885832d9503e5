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
    String::from_utf8(writer.into_inner()).expect("the report is UTF-8")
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
