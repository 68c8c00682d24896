//! What `kingpin lap` and `kingpin gg` print: the summary and the JSON.

use super::run::*;
use kingpin_vehicle::Start;
use serde_json::{json, Value};

const G: f64 = kingpin_vehicle::G;

/// A time as m:ss.sss.
fn clock(t: f64) -> String {
    let m = (t / 60.0).floor();
    format!("{}:{:06.3}", m as u64, t - 60.0 * m)
}

impl LapRun {
    fn start_text(&self) -> String {
        match self.start {
            Start::Flying => "flying lap".into(),
            Start::From(0.0) => "from standing".into(),
            Start::From(v) => format!("from {:.1} km/h", v * 3.6),
        }
    }

    /// The summary `kingpin lap` prints.
    pub fn text(&self) -> String {
        let (l, t) = (&self.lap, &self.track);
        let mut out = String::new();
        let slowest = l
            .speed
            .iter()
            .enumerate()
            .fold((0, f64::INFINITY), |b, (i, v)| if *v < b.1 { (i, *v) } else { b });
        let fastest = l
            .speed
            .iter()
            .enumerate()
            .fold((0, 0.0), |b, (i, v)| if *v > b.1 { (i, *v) } else { b });
        let n = l.ax.len().max(1) as f64;
        let throttle = l.ax.iter().filter(|a| **a > 1e-6).count() as f64 / n;
        let braking = l.ax.iter().filter(|a| **a < -1e-6).count() as f64 / n;
        outln!(
            out,
            "{} on {} ({:.0} m, {}): {} {} ({:.3} s)",
            self.name,
            t.name,
            t.length(),
            if t.closed { "closed" } else { "open" },
            self.start_text(),
            clock(l.time),
            l.time
        );
        outln!(
            out,
            "  top speed {:.1} km/h at {:.0} m; slowest {:.1} km/h at {:.0} m; accelerating on {:.0} % of the distance, braking on {:.0} %",
            fastest.1 * 3.6,
            l.distance[fastest.0],
            slowest.1 * 3.6,
            l.distance[slowest.0],
            100.0 * throttle,
            100.0 * braking
        );
        let s = self.sectors();
        outln!(out, "  thirds: {:.3} / {:.3} / {:.3} s", s[0], s[1], s[2]);
        let ay = l.ay.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let ax = l.ax.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        outln!(out, "  largest lateral {:.2} g, longitudinal {:.2} g", ay / G, ax / G);
        out
    }

    /// `kingpin lap --json`: SI, the traces as arrays.
    pub fn to_json(&self) -> Value {
        let l = &self.lap;
        json!({
            "car": self.name,
            "car_file": self.car_file.display().to_string(),
            "track": self.track.name,
            "length_m": self.track.length(),
            "closed": self.track.closed,
            "start": self.start_text(),
            "time_s": l.time,
            "sectors_s": self.sectors(),
            "top_speed_m_s": l.top_speed,
            "passes": l.passes,
            "notes": self.notes,
            "distance_m": l.distance,
            "speed_m_s": l.speed,
            "ax_m_s2": l.ax,
            "ay_m_s2": l.ay,
            "elapsed_s": l.elapsed,
            "gear": l.gear.iter().map(|g| g.map(|k| k + 1)).collect::<Vec<_>>(),
        })
    }
}

impl GgRun {
    /// The table `kingpin gg` prints.
    pub fn text(&self) -> String {
        let mut out = String::new();
        outln!(out, "{}: g-g-V envelope (point mass)", self.name);
        outln!(out, "  {:>8} {:>10} {:>12} {:>12}", "V km/h", "ay max g", "drive g", "brake g");
        for s in &self.slices {
            let mid = s.ay.len() / 2;
            outln!(
                out,
                "  {:>8.1} {:>10.3} {:>12.3} {:>12.3}",
                s.speed * 3.6,
                s.ay_max / G,
                s.ax_drive[mid] / G,
                s.ax_brake[mid] / G
            );
        }
        out
    }

    /// `kingpin gg --json`.
    pub fn to_json(&self) -> Value {
        json!({"car": self.name, "slices": self.slices})
    }
}
