//! The finger-mouse command line: synthetic clips, offline tracking, and the
//! evaluation tables of the README.
//!
//! ```text
//! finger-mouse synth --scene NAME --out clip.y4m [--truth truth.json] [--seed S] [--size WxH]
//! finger-mouse track --input clip.y4m --init X,Y,W,H [--method M] [--particles N] [--seed S]
//! finger-mouse eval [--scene NAME | --all] [--seeds K] [--redetect]
//! finger-mouse eval-pointer [--seeds K]
//! ```

// The command line is native only (files, `std::time::Instant`): for wasm32
// (which `cargo test --target wasm32-unknown-unknown --test NAME` builds it
// for) it is an empty crate.

use finger_mouse::scenes::{SCENE_NAMES, Scene};
use finger_mouse::tracking::tracker::METHOD_NAMES;
use finger_mouse::{Error, Frame, Method, Rect, Tracker, TrackerConfig, y4m};
use finger_mouse_tools::eval::{Summary, evaluate};
use std::collections::HashMap;
use std::io::{BufWriter, Write};
use std::process::ExitCode;

const USAGE: &str = "\
finger-mouse: fingertip tracking after Zhu (2011), on synthetic or recorded clips

USAGE:
  finger-mouse synth --scene NAME --out clip.y4m [--truth truth.json] [--seed S] [--size WxH]
      Render a synthetic scene as a YUV4MPEG2 clip (C420, BT.601), and its
      exact truth as JSON.
  finger-mouse track --input clip.y4m --init X,Y,W,H [--method M] [--particles N] [--seed S]
      Track a clip from the box X,Y,W,H (top-left pixel and size) of frame 0.
      Prints CSV frame,x,y,confidence,lost to stdout, frame 0 first.
  finger-mouse eval [--scene NAME | --all] [--seeds K] [--redetect]
      Error table (px) of every method at 50 and 200 particles, averaged over
      K seeds (default 10). --redetect turns re-acquisition on for every
      particle filter (off reproduces the thesis's filters).
  finger-mouse eval-pointer [--seeds K]
      Pointer table: the default tracker's tips on the hold, strokes and osu
      scenes through raw / thesis rule / one-euro / both, relative and
      absolute: jitter at rest, lag, path error, dwell clicks; K seeds
      (default 5).

  methods: adaptive (default), velocity, general, mean-shift
  scenes:  518, osu, circle-fast, jump, exit-reenter, distractor,
           blur-noise-jpeg, blur-fast, white-balance, hold
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(command) = args.first() else {
        eprint!("{USAGE}");
        return ExitCode::from(2);
    };
    let parsed = match parse_flags(&args[1..]) {
        Ok(p) => p,
        Err(msg) => return usage_error(&msg),
    };
    let result = match command.as_str() {
        "synth" => synth(&parsed),
        "track" => track(&parsed),
        "eval" => eval(&parsed),
        "eval-pointer" => eval_pointer(&parsed),
        "-h" | "--help" | "help" => {
            print!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        other => return usage_error(&format!("unknown command '{other}'")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Usage(msg)) => usage_error(&msg),
        Err(CliError::Run(e)) => {
            eprintln!("finger-mouse: {e}");
            ExitCode::FAILURE
        }
    }
}

enum CliError {
    Usage(String),
    Run(Error),
}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        CliError::Run(e)
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::Run(e.into())
    }
}

fn usage_error(msg: &str) -> ExitCode {
    eprintln!("finger-mouse: {msg}\n\n{USAGE}");
    ExitCode::from(2)
}

type Flags = HashMap<String, Option<String>>;

/// `--key value` pairs; `--key` alone (followed by another flag or nothing)
/// is a switch.
fn parse_flags(args: &[String]) -> Result<Flags, String> {
    let mut flags = Flags::new();
    let mut i = 0;
    while i < args.len() {
        let Some(key) = args[i].strip_prefix("--") else {
            return Err(format!("unexpected argument '{}'", args[i]));
        };
        let value = args.get(i + 1).filter(|v| !v.starts_with("--")).cloned();
        i += if value.is_some() { 2 } else { 1 };
        if flags.insert(key.to_string(), value).is_some() {
            return Err(format!("--{key} given twice"));
        }
    }
    Ok(flags)
}

fn check_known(flags: &Flags, known: &[&str]) -> Result<(), CliError> {
    for k in flags.keys() {
        if !known.contains(&k.as_str()) {
            return Err(CliError::Usage(format!("unknown option --{k}")));
        }
    }
    Ok(())
}

fn value<'a>(flags: &'a Flags, key: &str) -> Result<Option<&'a str>, CliError> {
    match flags.get(key) {
        None => Ok(None),
        Some(None) => Err(CliError::Usage(format!("--{key} needs a value"))),
        Some(Some(v)) => Ok(Some(v)),
    }
}

fn required<'a>(flags: &'a Flags, key: &str) -> Result<&'a str, CliError> {
    value(flags, key)?.ok_or_else(|| CliError::Usage(format!("--{key} is required")))
}

fn number<T: std::str::FromStr>(flags: &Flags, key: &str, default: T) -> Result<T, CliError> {
    match value(flags, key)? {
        None => Ok(default),
        Some(v) => v
            .parse()
            .map_err(|_| CliError::Usage(format!("--{key} {v}: not a valid number"))),
    }
}

fn synth(flags: &Flags) -> Result<(), CliError> {
    check_known(flags, &["scene", "out", "truth", "seed", "size"])?;
    let name = required(flags, "scene")?;
    let out = required(flags, "out")?;
    let seed = number(flags, "seed", 1u64)?;
    let scene = match value(flags, "size")? {
        None => Scene::named(name, seed)?,
        Some(s) => {
            let (w, h) = s
                .split_once('x')
                .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
                .ok_or_else(|| {
                    CliError::Usage(format!("--size {s}: expected WxH, e.g. 640x480"))
                })?;
            Scene::named_with_size(name, seed, w, h)?
        }
    };
    let file =
        std::fs::File::create(out).map_err(|e| Error::Io(format!("cannot create {out}: {e}")))?;
    y4m::write_scene(&scene, BufWriter::new(file))?;
    if let Some(path) = value(flags, "truth")? {
        let mut json = String::new();
        let b = scene.initial_box();
        json.push_str(&format!(
            "{{\"scene\":\"{}\",\"seed\":{},\"width\":{},\"height\":{},\"fps\":{},\"tapeSize\":{},\
             \"initialBox\":{{\"x\":{},\"y\":{},\"width\":{},\"height\":{}}},\"truth\":[",
            name,
            seed,
            scene.width(),
            scene.height(),
            scene.fps(),
            scene.tape_size(),
            b.x,
            b.y,
            b.width,
            b.height
        ));
        for i in 0..scene.len() {
            if i > 0 {
                json.push(',');
            }
            match scene.truth(i) {
                Some((x, y)) => json.push_str(&format!("[{x:.3},{y:.3}]")),
                None => json.push_str("null"),
            }
        }
        json.push_str("]}\n");
        std::fs::write(path, json).map_err(|e| Error::Io(format!("cannot write {path}: {e}")))?;
    }
    eprintln!(
        "finger-mouse: wrote {} frames of '{}' ({}×{}) to {out}",
        scene.len(),
        name,
        scene.width(),
        scene.height()
    );
    Ok(())
}

fn parse_box(s: &str) -> Result<Rect, CliError> {
    let v: Vec<i64> = s
        .split(',')
        .map(|p| p.trim().parse::<i64>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::Usage(format!("--init {s}: expected X,Y,W,H in whole pixels")))?;
    match v[..] {
        [x, y, w, h]
            if (i32::MIN as i64..=i32::MAX as i64).contains(&x)
                && (i32::MIN as i64..=i32::MAX as i64).contains(&y)
                && (0..=u32::MAX as i64).contains(&w)
                && (0..=u32::MAX as i64).contains(&h) =>
        {
            Ok(Rect::new(x as i32, y as i32, w as u32, h as u32))
        }
        _ => Err(CliError::Usage(format!(
            "--init {s}: expected four numbers X,Y,W,H"
        ))),
    }
}

fn tracker_config(flags: &Flags) -> Result<TrackerConfig, CliError> {
    let method = Method::parse(value(flags, "method")?.unwrap_or("adaptive"))?;
    Ok(TrackerConfig {
        method,
        particles: number(flags, "particles", 50usize)?,
        seed: number(flags, "seed", 1u64)?,
        ..TrackerConfig::default()
    })
}

fn track(flags: &Flags) -> Result<(), CliError> {
    check_known(flags, &["input", "init", "method", "particles", "seed"])?;
    let input = required(flags, "input")?;
    let window = parse_box(required(flags, "init")?)?;
    let config = tracker_config(flags)?;
    let file =
        std::fs::File::open(input).map_err(|e| Error::Io(format!("cannot open {input}: {e}")))?;
    let mut reader = y4m::Reader::new(std::io::BufReader::new(file))?;
    let (w, h) = (reader.width(), reader.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    if !reader.read_rgba_mut(&mut rgba)? {
        return Err(Error::Y4m(format!("{input} holds no frame")).into());
    }
    let mut tracker = Tracker::new(&Frame::new(&rgba, w, h)?, window, config)?;
    let out = std::io::stdout();
    let mut out = BufWriter::new(out.lock());
    writeln!(out, "frame,x,y,confidence,lost")?;
    let (cx, cy) = window.center();
    writeln!(out, "0,{cx:.3},{cy:.3},1.0000,false")?;
    let mut i = 1;
    while reader.read_rgba_mut(&mut rgba)? {
        let e = tracker.track(&Frame::new(&rgba, w, h)?)?;
        writeln!(
            out,
            "{i},{:.3},{:.3},{:.4},{}",
            e.x, e.y, e.confidence, e.lost
        )?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}

fn eval(flags: &Flags) -> Result<(), CliError> {
    check_known(flags, &["scene", "all", "seeds", "redetect"])?;
    let seeds = number(flags, "seeds", 10u64)?;
    if seeds == 0 || seeds > 1000 {
        return Err(CliError::Usage("--seeds must be from 1 to 1000".into()));
    }
    let scenes: Vec<&str> = match (value(flags, "scene")?, flags.contains_key("all")) {
        (Some(_), true) => {
            return Err(CliError::Usage(
                "give --scene NAME or --all, not both".into(),
            ));
        }
        (Some(s), false) => vec![s],
        (None, _) => SCENE_NAMES.to_vec(),
    };
    let redetect = flags.contains_key("redetect");
    let mut rows: Vec<(String, TrackerConfig)> = Vec::new();
    for m in [Method::Adaptive, Method::Velocity, Method::General] {
        for n in [50, 200] {
            rows.push((
                format!("{}-{n}", m.name()),
                TrackerConfig {
                    redetect,
                    ..TrackerConfig::with_method(m, n)
                },
            ));
        }
    }
    rows.push((
        "mean-shift".into(),
        TrackerConfig {
            redetect: false,
            ..TrackerConfig::with_method(Method::MeanShift, 1)
        },
    ));
    rows.push((
        "default (adaptive-50 + re-acquisition)".into(),
        TrackerConfig::default(),
    ));
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    let seed_list: Vec<u64> = (1..=seeds).collect();
    let out = std::io::stdout();
    let mut out = out.lock();
    writeln!(
        out,
        "Error in px against exact truth, pooled over {seeds} seeds; re-acquisition {} for the \
         method rows. methods: {}",
        if redetect { "on" } else { "off" },
        METHOD_NAMES.join(", ")
    )?;
    for scene in scenes {
        let summaries = evaluate(scene, &configs, &seed_list)?;
        writeln!(out, "\n### {scene}\n")?;
        writeln!(
            out,
            "| tracker | mean | median | p90 | % > 10 px | recovery (frames, mean / worst / never) | µs/frame |"
        )?;
        writeln!(out, "|---|---:|---:|---:|---:|---|---:|")?;
        for ((name, _), s) in rows.iter().zip(&summaries) {
            writeln!(out, "{}", row(name, s))?;
        }
        out.flush()?;
    }
    Ok(())
}

fn eval_pointer(flags: &Flags) -> Result<(), CliError> {
    use finger_mouse_tools::pointer_eval::{
        HOLD_FRAMES, MAX_LAG, POINTER_SCENES, REST_SPEED, SETTLE_FRAMES, Tally, evaluate,
    };
    check_known(flags, &["seeds"])?;
    let seeds = number(flags, "seeds", 5u64)?;
    if seeds == 0 || seeds > 1000 {
        return Err(CliError::Usage("--seeds must be from 1 to 1000".into()));
    }
    let r = evaluate(&(1..=seeds).collect::<Vec<_>>())?;
    let f = |v: f64, d: usize| {
        if v.is_nan() {
            "–".to_string()
        } else {
            format!("{v:.d$}")
        }
    };
    let out = std::io::stdout();
    let mut out = out.lock();
    let e = r.tuning.chosen;
    writeln!(
        out,
        "Pointer on the default tracker's tips (352×240 camera, 30 fps, 1280×720 page), pooled \
         over {seeds} seeds. Jitter: cursor motion per frame, page px, truth at rest \
         (< {REST_SPEED} px/frame) for more than {SETTLE_FRAMES} frames. Lag: peak of the \
         velocity cross-correlation, 0–{MAX_LAG} frames. Path error: RMS page px (relative: \
         best offset removed). False click: the mapped truth left the dwell radius in the \
         dwell time before it. Holds: rest ≥ {HOLD_FRAMES} frames, clicked exactly once. \
         One-euro: minCutoff {} Hz, beta {}, dCutoff {} Hz (the tuning procedure on these \
         seeds picks {} / {} / {}).",
        finger_mouse_tools::pointer_eval::TUNED_ONE_EURO.min_cutoff,
        finger_mouse_tools::pointer_eval::TUNED_ONE_EURO.beta,
        finger_mouse_tools::pointer_eval::TUNED_ONE_EURO.d_cutoff,
        e.min_cutoff,
        e.beta,
        e.d_cutoff
    )?;
    let tables = std::iter::once(("all scenes", &r.pooled))
        .chain(POINTER_SCENES.iter().copied().zip(&r.scenes));
    for (name, tallies) in tables {
        writeln!(out, "\n### {name}\n")?;
        writeln!(
            out,
            "| pointer | mapping | jitter at rest RMS / max | lag (frames) | path error | \
             false clicks / min of motion (count) | holds clicked once |"
        )?;
        writeln!(out, "|---|---|---:|---:|---:|---:|---:|")?;
        for (v, t) in r.variants.iter().zip(tallies.iter()) {
            let t: &Tally = t;
            writeln!(
                out,
                "| {} | {} | {} / {} | {} | {} | {} ({}) | {} of {} |",
                v.name,
                if v.config.mapping == finger_mouse::Mapping::Relative {
                    "relative"
                } else {
                    "absolute"
                },
                f(t.jitter_rms(), 2),
                if t.rest_frames == 0 {
                    "–".into()
                } else {
                    f(t.jitter_max(), 2)
                },
                f(t.lag_frames(), 2),
                f(t.path_rms(), 1),
                f(t.false_clicks_per_minute(), 2),
                t.false_clicks,
                t.holds_clicked_once,
                t.holds
            )?;
        }
    }
    writeln!(
        out,
        "\n### one-euro tuning (relative, N = 1, no dead zone)\n"
    )?;
    writeln!(
        out,
        "| minCutoff (Hz) | beta | jitter at rest RMS (first hold) | lag (frames) |"
    )?;
    writeln!(out, "|---:|---:|---:|---:|")?;
    for s in &r.tuning.steps {
        writeln!(
            out,
            "| {} | {} | {} | {} |",
            s.config.min_cutoff,
            s.config.beta,
            f(s.jitter_rms, 4),
            f(s.lag, 2)
        )?;
    }
    out.flush()?;
    Ok(())
}

fn row(name: &str, s: &Summary) -> String {
    let recovery = if s.events == 0 {
        "–".to_string()
    } else if s.recovery_frames.is_nan() {
        format!("never ({} events)", s.events)
    } else {
        format!(
            "{:.1} / {:.0} / {} of {}",
            s.recovery_frames, s.recovery_worst, s.never_recovered, s.events
        )
    };
    format!(
        "| {name} | {:.2} | {:.2} | {:.2} | {:.1} | {recovery} | {:.1} |",
        s.mean, s.median, s.p90, s.off_percent, s.us_per_frame
    )
}
