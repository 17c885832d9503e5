//! `swarmsim sweep plot` on a two-axis campaign: one line per value of `--series` with a
//! legend, pooled axes named, `--check` values drawn where their unit belongs or
//! refused, and filters that match nothing reported as such.

use std::path::PathBuf;

use crate::campaign_fixture::{CampaignFolder, trap_channel_campaign};
use crate::common::swarmsim;

/// 3 values of p x 2 start heights x 2 replicates of the trap channel, 20 s each: long
/// enough for the robot, 1.5 m out at 0.1 m/s, to reach the gap (`min_gap` is empty
/// while no obstacle is within sensing range).
fn campaign() -> String {
    trap_channel_campaign(
        12,
        2,
        r#"
[set]
simulation.duration = 20.0
[[axis]]
key = "controller.p"
values = [0.015, 0.05, 0.15]
[[axis]]
key = "robots.0.position.1"
values = [0.0, 0.004]
label = "start y"
"#,
    )
}

/// The swept campaign directory; the folder holding it is removed on drop.
struct Swept {
    _folder: CampaignFolder,
    dir: PathBuf,
}

fn swept() -> Swept {
    let folder = CampaignFolder::new(&campaign(), None);
    let (ok, stdout, stderr) = folder.sweep("dir", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("dir");
    Swept {
        _folder: folder,
        dir,
    }
}

impl Swept {
    /// `sweep plot DIR ARGS --format svg --name NAME`, ARGS split at spaces: (ok, svg
    /// text, stderr).
    fn plot(&self, name: &str, args: &str) -> (bool, String, String) {
        let mut all = vec!["sweep", "plot", self.dir.to_str().expect("utf-8")];
        all.extend(args.split_whitespace());
        all.extend_from_slice(&["--format", "svg", "--name", name]);
        let (ok, stdout, stderr) = swarmsim(&all);
        let svg = self.dir.join("plots").join(format!("{name}.svg"));
        let text = if ok {
            std::fs::read_to_string(&svg)
                .unwrap_or_else(|e| panic!("{}: {e}: {stdout}", svg.display()))
        } else {
            String::new()
        };
        (ok, text, stderr)
    }
}

/// The points of every `<polyline>` of colour `stroke`.
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|element| {
            let head = element.split("/>").next().unwrap_or("");
            head.to_ascii_lowercase()
                .contains(&format!("stroke=\"{}\"", stroke.to_ascii_lowercase()))
        })
        .map(|element| {
            let points = element
                .split("points=\"")
                .nth(1)
                .and_then(|p| p.split('"').next())
                .unwrap_or("");
            points
                .split_whitespace()
                .filter_map(|xy| xy.split_once(','))
                .map(|(x, y)| (x.parse().expect("x"), y.parse().expect("y")))
                .collect()
        })
        .collect()
}

/// The point counts of the polylines of colour `stroke` that span more than 100 px
/// across: the lines through the design points. Error-bar caps (21 px), legend samples
/// (24 px) and dashes (8 px, 3 points where one bends round a vertex) are shorter.
fn data_lines(svg: &str, stroke: &str) -> Vec<usize> {
    polylines(svg, stroke)
        .into_iter()
        .filter(|line| {
            let (lo, hi) = line
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.0), hi.max(p.0))
                });
            hi - lo > 100.0
        })
        .map(|line| line.len())
        .collect()
}

/// The text of every `<text>` element, trimmed (the SVG writer puts each on its own line).
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| t.split_once('>').map(|(_, rest)| rest))
        .filter_map(|t| t.split("</text>").next())
        .map(|t| {
            t.trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
        })
        .collect()
}

/// The attributes of the `<text>` element whose text is `content`.
fn text_attributes(svg: &str, content: &str) -> Option<Vec<(String, String)>> {
    svg.split("<text").skip(1).find_map(|t| {
        let (head, rest) = t.split_once('>')?;
        let text = rest.split("</text>").next()?.trim();
        (text == content).then(|| {
            head.split('"')
                .collect::<Vec<_>>()
                .chunks(2)
                .filter(|pair| pair.len() == 2)
                .map(|pair| {
                    let name = pair[0].trim().trim_end_matches('=').to_string();
                    (name, pair[1].to_string())
                })
                .collect()
        })
    })
}

const FIRST_SERIES: &str = "#1F77B4";
const SECOND_SERIES: &str = "#FF7F0E";

#[test]
fn series_lines_pooling_checks_and_empty_filters() {
    let swept = swept();
    // One line per start height, three points each, with a legend entry each.
    let (ok, svg, stderr) = swept.plot(
        "series",
        "--x controller.p --metric min_gap --series robots.0.position.1",
    );
    assert!(ok, "{stderr}");
    for colour in [FIRST_SERIES, SECOND_SERIES] {
        assert_eq!(
            data_lines(&svg, colour),
            vec![3],
            "one 3-point line in {colour}"
        );
    }
    let legend = texts(&svg);
    for value in ["0", "0.004"] {
        assert!(
            legend.iter().any(|t| t == &format!("start y = {value}")),
            "legend entry for {value}: {legend:?}"
        );
    }
    assert!(
        !stderr.contains("pooled") && !stderr.contains("averages"),
        "{stderr}"
    );
    let series_strokes = polylines(&svg, FIRST_SERIES).len();

    // Without --series the second axis is pooled: said on stderr and in the subtitle.
    let (ok, svg, stderr) = swept.plot("pooled", "--x controller.p --metric min_gap");
    assert!(ok, "{stderr}");
    assert!(
        stderr.contains(
            "warning: each point averages runs with different `robots.0.position.1` (0, 0.004)"
        ),
        "{stderr}"
    );
    assert!(
        texts(&svg)
            .iter()
            .any(|t| t.contains("pooled over `robots.0.position.1` (0, 0.004)")),
        "{:?}",
        texts(&svg)
    );
    assert_eq!(data_lines(&svg, FIRST_SERIES), vec![3]);
    assert_eq!(data_lines(&svg, SECOND_SERIES), Vec::<usize>::new());
    // --pool mean names the choice: no warning, the subtitle still says it.
    let (ok, svg, stderr) =
        swept.plot("pool_mean", "--x controller.p --metric min_gap --pool mean");
    assert!(ok, "{stderr}");
    assert!(!stderr.contains("warning"), "{stderr}");
    assert!(
        texts(&svg)
            .iter()
            .any(|t| t.contains("pooled over `robots.0.position.1`"))
    );

    // delta_e is in metres, like min_gap: a curve on the metric's axis, one per series
    // value, over the three design points.
    let (ok, svg, stderr) = swept.plot(
        "delta_e",
        "--x controller.p --metric min_gap --series robots.0.position.1 --check delta_e",
    );
    assert!(ok, "{stderr}");
    let legend = texts(&svg);
    assert!(
        legend.iter().any(|t| t == "check: delta_e (start y = 0)"),
        "{legend:?}"
    );
    // The dashed curve is drawn as segments in its series' colour, beside the line.
    let strokes = polylines(&svg, FIRST_SERIES).len();
    assert!(strokes > series_strokes + 2, "dashes drawn: {strokes}");
    assert_eq!(data_lines(&svg, FIRST_SERIES), vec![3]);
    // p_max_geometric has the x axis's unit: a vertical line along x.
    let (ok, _, stderr) = swept.plot(
        "p_max",
        "--x controller.p --metric min_gap --check p_max_geometric --pool mean",
    );
    assert!(ok, "{stderr}");
    // A length on a count's axis and on p's axis: refused, with both units.
    let (ok, _, stderr) = swept.plot(
        "refused",
        "--x controller.p --metric trapped.count --check delta_e",
    );
    assert!(!ok);
    assert!(
        stderr.contains("--check delta_e is in m, but the x axis `controller.p` is in the shape parameter p and the metric `trapped.count` in a count"),
        "{stderr}"
    );
    let (ok, _, stderr) = swept.plot(
        "heat_check",
        "--x controller.p --y robots.0.position.1 --metric min_gap --check delta_e",
    );
    assert!(!ok);
    assert!(
        stderr.contains("which a heat map shows as colour"),
        "{stderr}"
    );

    // A filter that matches nothing says so, and which values there are.
    let (ok, _, stderr) = swept.plot(
        "nothing",
        "--x controller.p --metric min_gap --where robots.0.position.1=7",
    );
    assert!(!ok);
    assert!(!stderr.contains("cannot read"), "{stderr}");
    assert!(
        stderr.contains("--where matches none of the 12 rows: `robots.0.position.1` = 7 (the table has 0, 0.004)"),
        "{stderr}"
    );

    // The heat map's colour bar: round ticks, and the whole metric name along it.
    let (ok, svg, stderr) = swept.plot(
        "heat",
        "--x controller.p --y robots.0.position.1 --metric min_gap",
    );
    assert!(ok, "{stderr}");
    let all = texts(&svg);
    assert!(all.iter().any(|t| t == "mean min_gap"), "{all:?}");
    // min_gap spans 0.0099 to 0.0336 m: round ticks every 0.005 between the ends, none of
    // which the axes (0.001 steps on y, 0.02 steps on x) write with three decimals.
    for tick in ["0.010", "0.015", "0.020", "0.025", "0.030", "0.0336"] {
        assert!(
            all.iter().any(|t| t == tick),
            "colour-bar tick {tick}: {all:?}"
        );
    }

    // A long metric name along the bar fits inside the figure: it is written upwards
    // from its anchor, and even at 0.6 em a character (wider than this font's average)
    // it ends below the top edge.
    let metric = "analytic_collisions.robot_obstacle";
    let (ok, svg, stderr) = swept.plot(
        "long_name",
        &format!("--x controller.p --y robots.0.position.1 --metric {metric}"),
    );
    assert!(ok, "{stderr}");
    let label = format!("mean {metric}");
    let attributes = text_attributes(&svg, &label).unwrap_or_else(|| panic!("{label}: {svg}"));
    let number = |name: &str| -> f64 {
        attributes
            .iter()
            .find(|(n, _)| n == name)
            .and_then(|(_, v)| v.parse().ok())
            .unwrap_or_else(|| panic!("{name} of {label}: {attributes:?}"))
    };
    let (x, y, size) = (number("x"), number("y"), number("font-size"));
    let transform = attributes
        .iter()
        .find(|(n, _)| n == "transform")
        .map(|(_, v)| v.as_str());
    assert_eq!(transform, Some(format!("rotate(270, {x}, {y})").as_str()));
    let width: f64 = svg
        .split("width=\"")
        .nth(1)
        .and_then(|w| w.split('"').next())
        .and_then(|w| w.parse().ok())
        .expect("svg width");
    assert!(x + size <= width, "x {x} + {size} beyond {width}");
    assert!(
        y - 0.6 * size * label.len() as f64 >= 0.0,
        "label from y {y} up, {} characters at {size} px, runs past the top",
        label.len()
    );
}
