//! Bad campaign input: each is refused before anything runs, with a message naming the
//! file, the key or run, and the value.

use crate::campaign_fixture::{CampaignFolder, SPAWN_SCENARIO};

/// Sweeps `campaign` (with the spawn scenario as `base.toml`) and returns stderr; the
/// sweep must fail and leave no campaign directory.
fn refused(campaign: &str, extra: &[&str]) -> String {
    let folder = CampaignFolder::new(campaign, Some(SPAWN_SCENARIO));
    let (ok, stdout, stderr) = folder.sweep("out", extra);
    assert!(!ok, "accepted: {campaign}\n{stdout}");
    assert!(
        !folder.out("out").exists(),
        "a refused campaign wrote output"
    );
    stderr
}

const AXIS: &str = "[[axis]]\nkey = \"controller.p\"\nvalues = [0.01]\n";

#[test]
fn unknown_campaign_key() {
    let e = refused(
        &format!("scenario = \"base.toml\"\nreplicate = 3\n{AXIS}"),
        &[],
    );
    assert!(e.contains("campaign.toml:2:1: `replicate`"), "{e}");
    assert!(e.contains("unknown field `replicate`"), "{e}");
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nvalue = [1.0]\n",
        &[],
    );
    assert!(
        e.contains("campaign.toml:4:1: `axis[0].value`") && e.contains("unknown field"),
        "{e}"
    );
}

#[test]
fn unknown_scenario_key_path() {
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.q\"\nvalues = [1.0]\n",
        &[],
    );
    assert!(e.contains("run r00000: axis `controller.q` = 1"), "{e}");
    assert!(e.contains("unknown field `q`"), "{e}");
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"obstacles.3.radius\"\nvalues = [1.0]\n",
        &[],
    );
    assert!(
        e.contains("campaign.toml:3:7: `axis[0].key` = \"obstacles.3.radius\""),
        "{e}"
    );
    assert!(
        e.contains("index 3 is out of range: the list has 1 entries"),
        "{e}"
    );
}

#[test]
fn a_value_that_breaks_the_scenario_names_run_axis_and_value() {
    let campaign = "scenario = \"base.toml\"\nreplicates = 2\n[[axis]]\nkey = \"controller.k\"\nvalues = [1.0, 2.0]\n[[axis]]\nkey = \"obstacles.0.radius\"\nvalues = [0.3, -1.0]\n";
    let e = refused(campaign, &[]);
    assert!(
        e.contains("run r00002: axis `obstacles.0.radius` = -1"),
        "{e}"
    );
    assert!(
        e.contains("must be a finite number greater than zero"),
        "{e}"
    );
}

/// A point's error is placed in the files as written: the campaign file's axis value,
/// then the key in the base scenario (not in the run's generated text), and nothing runs.
#[test]
fn a_breaking_value_points_at_the_campaign_value_and_the_base_file() {
    let campaign = "scenario = \"base.toml\"\nreplicates = 2\n[[axis]]\nkey = \"controller.k\"\nvalues = [1.0, 2.0]\n[[axis]]\nkey = \"obstacles.0.radius\"\nvalues = [0.3, -1.0]\n";
    let e = refused(campaign, &[]);
    assert!(
        e.contains("campaign.toml:8:16: run r00002: axis `obstacles.0.radius` = -1: "),
        "{e}"
    );
    assert!(
        e.contains("base.toml:24:10: `obstacles[0].radius` = -1.0: must be a finite number greater than zero (the value is the override obstacles.0.radius=-1.0)"),
        "{e}"
    );
    assert!(!e.contains("[run "), "the generated text is named: {e}");
    // An axis whose value breaks another key of the base: that key, at its line there.
    let campaign =
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"robot.radius\"\nvalues = [0.1, 0.2]\n";
    let e = refused(campaign, &[]);
    assert!(
        e.contains("campaign.toml:4:16: run r00001: axis `robot.radius` = 0.2: "),
        "{e}"
    );
    assert!(
        e.contains(
            "base.toml:20:15: `spawn[0].min_spacing` = 0.25: must exceed the robot diameter"
        ),
        "{e}"
    );
    assert!(!e.contains("[run "), "the generated text is named: {e}");
    // `sweep plan` refuses it the same way, before writing anything.
    let folder = CampaignFolder::new(campaign, Some(SPAWN_SCENARIO));
    let (ok, _, plan) =
        crate::common::swarmsim(&["sweep", "plan", folder.campaign().to_str().expect("utf-8")]);
    assert!(
        !ok && plan.contains("base.toml:20:15: `spawn[0].min_spacing`"),
        "{plan}"
    );
    assert_eq!(
        std::fs::read_dir(folder.dir.path()).expect("list").count(),
        2,
        "`sweep plan` wrote a file"
    );
}

/// A value on no line of the campaign (a range axis) names the axis's key instead.
#[test]
fn a_breaking_range_value_points_at_the_axis_key() {
    let campaign = "scenario = \"base.toml\"\n[[axis]]\nkey = \"obstacles.0.radius\"\nstart = 0.3\nstop = -1.0\nnum = 3\n";
    let e = refused(campaign, &[]);
    assert!(
        e.contains("campaign.toml:3:7: run r00001: axis `obstacles.0.radius` = -0.35"),
        "{e}"
    );
    assert!(e.contains("base.toml:24:10: `obstacles[0].radius`"), "{e}");
}

#[test]
fn empty_axis() {
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nvalues = []\n",
        &[],
    );
    assert!(
        e.contains("campaign.toml:4:10: `axis[0].values` = []: an axis needs at least one value"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nstart = 0.1\nstop = 1.0\nnum = 0\n",
        &[],
    );
    assert!(
        e.contains("`axis[0].num` = 0: an axis needs at least one value"),
        "{e}"
    );
}

#[test]
fn shard_beyond_the_count() {
    let e = refused(
        &format!("scenario = \"base.toml\"\n{AXIS}"),
        &["--shard", "3/2"],
    );
    assert!(
        e.contains("--shard 3/2: I must be below N: shards are numbered 0 to 1"),
        "{e}"
    );
}

#[test]
fn other_refusals() {
    let e = refused("scenario = \"missing.toml\"\n", &[]);
    assert!(
        e.contains("campaign.toml:1:12: `scenario` = \"missing.toml\": cannot read"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.1, 0.2]\nzip = \"a\"\n[[axis]]\nkey = \"controller.k\"\nvalues = [1.0]\nzip = \"a\"\n",
        &[],
    );
    assert!(
        e.contains("`axis[1].zip` = \"a\": axes zipped together need the same number of values"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nmin = 0.1\nmax = 0.2\nsamples = 3\n",
        &[],
    );
    assert!(
        e.contains("need `design = \\\"random\\\"`") || e.contains("need `design = \"random\"`"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"simulation.seed\"\nvalues = [1]\n",
        &[],
    );
    assert!(e.contains("derived from the campaign `seed`"), "{e}");
    let e = refused(
        "scenario = \"base.toml\"\n[slurm]\nextra = [\"--qos=low\", \"account=proj42\"]\n",
        &[],
    );
    assert!(
        e.contains("`slurm.extra[1]` = \"account=proj42\": each entry is one sbatch option"),
        "{e}"
    );
}

/// An axis key is any TOML string: one holding a newline is printed escaped, so the
/// error stays one line instead of splitting into lines that read as separate errors.
#[test]
fn an_axis_key_with_a_newline_is_printed_escaped() {
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.k\\nx\"\nvalues = [1.0]\n",
        &[],
    );
    assert!(
        e.contains("run r00000: axis `controller.k\\nx` = 1: "),
        "{e}"
    );
    assert!(!e.contains("k\nx"), "a raw newline was printed:\n{e}");
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"a\\n.b\"\nvalues = [1.0]\n[[axis]]\nkey = \"a\\n.b\"\nvalues = [2.0]\n",
        &[],
    );
    assert!(
        e.contains("`axis[1].key` = \"a\\n.b\": the key is already varied by axis[0]"),
        "{e}"
    );
    assert!(!e.contains("a\n.b"), "a raw newline was printed:\n{e}");
}
