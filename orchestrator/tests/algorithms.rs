//! Issue 12, item 4: the Gauss-Seidel master next to Jacobi, and the independence check.
//!
//! The reference is a hand-written recurrence of the exact step of FirstOrder,
//! y(t + h) = k u + (y(t) - k u) exp(-h / T) (the example integrates exactly), applied to a
//! chain u = 1.5 -> lag1 (k = 2, T = 0.5) -> lag2 (k = 1, T = 0.25): under Jacobi lag2 steps
//! from t_k with lag1's output at t_k, under Gauss-Seidel (lag1 first) with lag1's output at
//! t_(k+1).

mod common;

use std::path::Path;
use std::sync::Arc;

use common::*;
use orchestrator::fmu::Fmu;
use orchestrator::hook::NoHook;
use orchestrator::independence;
use orchestrator::master::Profiling;
use orchestrator::plan::{self, Algorithm, Plan};
use orchestrator::run::{self, Mode};
use orchestrator::scenario::Scenario;

const CHAIN: &str = r#"
stop = 1.0
step = 0.01
{TOP}
connections = ["lag1.y -> lag2.u"]
record = ["lag1.y", "lag2.y"]

[[instances]]
name = "{FIRST}"
fmu = "{FMU}"
start = { k = {K_FIRST}, T = {T_FIRST} }

[[instances]]
name = "{SECOND}"
fmu = "{FMU}"
start = { k = {K_SECOND}, T = {T_SECOND} }
"#;

/// The chain with lag1 listed first (or second, with `swapped`), a constant u = 1.5 into
/// lag1, and `top` keys.
fn chain(dir: &Path, top: &str, swapped: bool) -> (Scenario, Vec<Arc<Fmu>>) {
    let (first, second) = if swapped {
        ("lag2", "lag1")
    } else {
        ("lag1", "lag2")
    };
    let k_t = |name: &str| {
        if name == "lag1" {
            ("2.0", "0.5")
        } else {
            ("1.0", "0.25")
        }
    };
    let text = CHAIN
        .replace("{TOP}", top)
        .replace("{FIRST}", first)
        .replace("{SECOND}", second)
        .replace("{K_FIRST}", k_t(first).0)
        .replace("{T_FIRST}", k_t(first).1)
        .replace("{K_SECOND}", k_t(second).0)
        .replace("{T_SECOND}", k_t(second).1)
        + "\n[[sources]]\ntype = \"constant\"\ntarget = \"lag1.u\"\nvalue = 1.5\n";
    let path = write_scenario(dir, "chain.toml", &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    (s, fmus)
}

fn run(p: &Plan, dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let r = run::execute(p, Mode::Fmi, dir, false, &NoHook).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    read_csv(&dir.join("results.csv"))
}

/// lag1 and lag2 by the recurrence; `fresh`: lag2 steps with lag1's new output.
fn reference(fresh: bool) -> Vec<(f64, f64)> {
    let (h, u) = (0.01, 1.5);
    let step = |y: f64, k: f64, t: f64, u: f64| k * u + (y - k * u) * (-h / t).exp();
    let (mut y1, mut y2) = (0.0, 0.0);
    let mut out = vec![(y1, y2)];
    for _ in 0..100 {
        let next1 = step(y1, 2.0, 0.5, u);
        y2 = step(y2, 1.0, 0.25, if fresh { next1 } else { y1 });
        y1 = next1;
        out.push((y1, y2));
    }
    out
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let c = header.iter().position(|h| h == name).unwrap();
    rows.iter().map(|r| r[c]).collect()
}

/// Jacobi and Gauss-Seidel each match their recurrence (to rounding), differ from each
/// other, and Gauss-Seidel with the consumer first equals Jacobi bit for bit.
#[test]
fn gauss_seidel_feeds_the_new_outputs_forward() {
    let dir = tempdir();
    let (s, fmus) = chain(dir.path(), "", false);
    let jacobi = plan::build(&s, &fmus, &[], &[]).unwrap();
    assert_eq!(jacobi.algorithm, Algorithm::Jacobi);
    let (gs_s, _) = chain(dir.path(), "algorithm = \"gauss-seidel\"", false);
    let gs = plan::build(&gs_s, &fmus, &[], &[]).unwrap();
    assert_eq!(gs.algorithm, Algorithm::GaussSeidel { order: vec![0, 1] });
    let (hj, rj) = run(&jacobi, &dir.path().join("j"));
    let (hg, rg) = run(&gs, &dir.path().join("g"));
    for (rows, header, fresh) in [(&rj, &hj, false), (&rg, &hg, true)] {
        let expect = reference(fresh);
        let (y1, y2) = (
            column(header, rows, "lag1.y"),
            column(header, rows, "lag2.y"),
        );
        for (k, (a, b)) in expect.iter().enumerate() {
            assert!(
                (y1[k] - a).abs() < 1e-14 && (y2[k] - b).abs() < 1e-14,
                "row {k} (fresh = {fresh}): {} {} vs {a} {b}",
                y1[k],
                y2[k]
            );
        }
    }
    let (j2, g2) = (column(&hj, &rj, "lag2.y"), column(&hg, &rg, "lag2.y"));
    assert!((j2[1] - g2[1]).abs() > 1e-4, "{} {}", j2[1], g2[1]);

    let mut reversed = gs_s.clone();
    reversed.order = Some((vec!["lag2".into(), "lag1".into()], "test".into()));
    let rev = plan::build(&reversed, &fmus, &[], &[]).unwrap();
    assert_eq!(rev.algorithm, Algorithm::GaussSeidel { order: vec![1, 0] });
    run(&rev, &dir.path().join("r"));
    assert_eq!(
        std::fs::read(dir.path().join("r/results.csv")).unwrap(),
        std::fs::read(dir.path().join("j/results.csv")).unwrap()
    );
}

/// Profiling measures and changes nothing else. Under each algorithm the runs profiled by
/// steps and by exchange write results.csv byte for byte as the plain run (the reference:
/// the plain run, itself checked against the recurrence above), and the split adds up: each
/// instance's steps (and, profiled by exchange, its get/set calls) took time, and the laps,
/// consecutive intervals of the loop, sum to at most the loop time.
#[test]
fn profiling_changes_no_result_and_its_parts_add_up() {
    let dir = tempdir();
    let (s, fmus) = chain(dir.path(), "", false);
    let jacobi = plan::build(&s, &fmus, &[], &[]).unwrap();
    let (gs_s, _) = chain(dir.path(), "algorithm = \"gauss-seidel\"", false);
    let gs = plan::build(&gs_s, &fmus, &[], &[]).unwrap();
    let mut sequential = plan::build(&s, &fmus, &[], &[]).unwrap();
    sequential.algorithm = Algorithm::SequentialExchange { order: vec![1, 0] };
    for (name, p) in [("jacobi", &jacobi), ("gs", &gs), ("seq", &sequential)] {
        let plain = dir.path().join(format!("{name}-off"));
        run(p, &plain);
        let expect = std::fs::read(plain.join("results.csv")).unwrap();
        for profiling in [Profiling::Steps, Profiling::Exchange] {
            let out = dir.path().join(format!("{name}-{profiling:?}"));
            let r = run::execute_with(p, Mode::Fmi, &out, false, profiling, &NoHook).unwrap();
            assert!(r.error.is_none(), "{:?}", r.error);
            assert_eq!(
                std::fs::read(out.join("results.csv")).unwrap(),
                expect,
                "{name} {profiling:?}"
            );
            let prof = r.metrics.profile.unwrap();
            let exchanged = profiling == Profiling::Exchange;
            assert_eq!(prof.do_step.len(), 2);
            assert_eq!(prof.exchange.len(), if exchanged { 2 } else { 0 });
            assert!(
                prof.do_step
                    .values()
                    .chain(prof.exchange.values())
                    .all(|s| *s > 0.0),
                "{name} {profiling:?}: {prof:?}"
            );
            let parts: f64 = prof.do_step.values().chain(prof.exchange.values()).sum();
            assert!(
                parts <= r.metrics.loop_time && prof.master >= 0.0,
                "{name} {profiling:?}: {parts} of {} ({prof:?})",
                r.metrics.loop_time
            );
        }
    }
}

/// The derived order puts a producer before its consumer whatever the scenario's order;
/// a given order must name every instance once.
#[test]
fn the_order_is_derived_from_the_connections_or_checked() {
    let dir = tempdir();
    let (s, fmus) = chain(dir.path(), "algorithm = \"gauss-seidel\"", true);
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    // lag2 is instance 0, lag1 instance 1: lag1 feeds lag2, so it steps first.
    assert_eq!(p.algorithm, Algorithm::GaussSeidel { order: vec![1, 0] });
    for (order, needle) in [
        ("[\"lag1\"]", "missing: lag2"),
        ("[\"lag1\", \"lag1\", \"lag2\"]", "`lag1` twice"),
        ("[\"lag1\", \"lag3\", \"lag2\"]", "no instance `lag3`"),
    ] {
        let (s, fmus) = chain(
            dir.path(),
            &format!("algorithm = \"gauss-seidel\"\norder = {order}"),
            true,
        );
        let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
        assert!(
            e.contains(needle) && e.contains("`order` (") && e.contains("chain.toml:"),
            "{e}"
        );
    }
    // Jacobi ignores an order, with a warning.
    let (s, fmus) = chain(dir.path(), "order = [\"lag2\", \"lag1\"]", true);
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    assert_eq!(p.algorithm, Algorithm::Jacobi);
    assert!(
        p.warnings
            .iter()
            .any(|w| w.contains("the order is for Gauss-Seidel")),
        "{:?}",
        p.warnings
    );
}

/// Without direct feedthrough the exchange order does not matter (the two FirstOrders);
/// with it (Gain, y = k u, between the source and a FirstOrder) it does: the sequential
/// exchange reads Gain's y after setting u, Jacobi before.
#[test]
fn the_exchange_order_exposes_direct_feedthrough() {
    let dir = tempdir();
    let (s, fmus) = chain(dir.path(), "", false);
    let r = independence::check(&s, &fmus, &dir.path().join("lags"), &NoHook).unwrap();
    assert!(r.exchange_order.identical, "{r:?}");
    assert!(!r.stepping_schedule.identical, "{r:?}");
    let d = &r.stepping_schedule.differences[0];
    assert_eq!(d.variable, "lag2.y");
    assert_eq!(d.first_t, 0.01);
    assert!(!r.independent());
    // FirstOrder keeps no time: an accumulating master changes only the source's values
    // at rounding level (its table evaluated at t_k + a few ulps).
    assert!(r.clock_independent(), "{:?}", r.master_clock);

    let text = format!(
        "stop = 1.0\nstep = 0.01\nconnections = [\"gain.y -> lag.u\"]\nrecord = [\"gain.y\", \"lag.y\"]\n\n\
         [[instances]]\nname = \"gain\"\nfmu = \"{}\"\nstart = {{ k = 3.0 }}\n\n\
         [[instances]]\nname = \"lag\"\nfmu = \"{{FMU}}\"\n\n\
         [[sources]]\ntype = \"table\"\ntarget = \"gain.u\"\ntime = [0.0, 1.0]\nvalues = [0.0, 1.0]\n",
        gain_fmu().display()
    );
    let path = write_scenario(dir.path(), "gain.toml", &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let r = independence::check(&s, &fmus, &dir.path().join("gain"), &NoHook).unwrap();
    assert!(!r.exchange_order.identical, "{r:?}");
    let names: Vec<&str> = r
        .exchange_order
        .differences
        .iter()
        .map(|d| d.variable.as_str())
        .collect();
    // gain.y at t_k: 3 u(t_k) after the sequential exchange, 3 u(t_(k-1)) under Jacobi.
    let gy = r
        .exchange_order
        .differences
        .iter()
        .find(|d| d.variable == "gain.y")
        .unwrap();
    assert_eq!(gy.first_t, 0.01, "{names:?}");
    assert!((gy.other - gy.jacobi - 0.03).abs() < 1e-12, "{gy:?}");
    assert!(names.contains(&"lag.y"), "{names:?}");
}
