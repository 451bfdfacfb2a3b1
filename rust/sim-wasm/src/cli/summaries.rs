//! Human-readable run summaries: one line per generation, and the species
//! champions' behaviours and the distances between them at the end.

use crate::evolution::{flags, species_variety, Evolution, GenerationReport};
use crate::scoring::Gait;

/// A champion's gait in a few lines: the creature's figures, then one line per foot.
pub fn gait_summary(g: &Gait) -> String {
    let cot = g
        .cost_of_transport
        .map_or_else(|| "n/a (did not move)".to_string(), |c| format!("{c:.3}"));
    let mut out = format!(
        "gait: step frequency {:.2} Hz (max over {} feet), duty factor {:.2} (mean), mean speed {:.3} m/s over {:.2} m, effort {:.1} J, cost of transport {cot}",
        g.step_frequency_hz,
        g.feet.len(),
        g.duty_factor,
        g.mean_speed_m_s,
        g.distance_m,
        g.effort_j,
    );
    for f in &g.feet {
        out.push_str(&format!(
            "\n  {:<16} {:>6.2} Hz  duty {:.2}",
            f.part, f.step_frequency_hz, f.duty_factor
        ));
    }
    out
}

/// One line of statistics for a generation.
pub fn generation_line(r: &GenerationReport) -> String {
    let solved = if r.champion_solved {
        "yes".to_string()
    } else if r.solved_count > 0 {
        format!("no ({} others)", r.solved_count)
    } else {
        "no".to_string()
    };
    let broken = if r.energy_flagged_count > 0 {
        format!(
            "  broken {} ({} free energy)",
            r.broken_count, r.energy_flagged_count
        )
    } else if r.broken_count > 0 {
        format!("  broken {}", r.broken_count)
    } else {
        String::new()
    };
    format!(
        "gen {:>4}  best {:>10.3}  mean {:>10.3}  species {:>3}  solved {solved:<12} {:>6.2} s{broken}",
        r.neat.generation, r.neat.best_fitness, r.neat.mean_fitness, r.neat.species_count, r.wall_seconds
    )
}

/// The end-of-run summary: species, each champion's behaviour, distances.
pub fn variety_summary(evolution: &Evolution) -> String {
    let names = evolution.task().loaded().behaviour_spec();
    let champions = evolution.species_champions();
    let mut out = format!(
        "{} species in the last generation; champion behaviours ({}):\n",
        champions.len(),
        names.names().join(", ")
    );
    for c in champions {
        let v: Vec<String> = c.behaviour.iter().map(|x| format!("{x:.2}")).collect();
        out.push_str(&format!(
            "  species {:>3} ({:>3} members) fitness {:>10.3} solved {:<3} [{}]\n",
            c.species,
            c.size,
            c.fitness,
            if c.flags & flags::SOLVED != 0 {
                "yes"
            } else {
                "no"
            },
            v.join(", ")
        ));
    }
    let variety = species_variety(evolution);
    if champions.len() > 1 {
        out.push_str("behaviour distances between species champions:\n");
        for (c, row) in champions.iter().zip(&variety.matrix) {
            let cells: Vec<String> = row.iter().map(|d| format!("{d:>6.2}")).collect();
            out.push_str(&format!("  {:>3} {}\n", c.species, cells.join(" ")));
        }
        out.push_str(&format!(
            "mean distance {:.3}, min distance {:.3}\n",
            variety.mean, variety.min
        ));
    }
    out
}
