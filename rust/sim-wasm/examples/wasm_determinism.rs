//! Fingerprints of scripted episodes, to compare native and WASM bit for bit.
//!
//! Natively: `cargo run --release -p sim-wasm --example wasm_determinism`
//! prints one FNV-1a hash of every pose float of each built-in task under a
//! sine brain. For WASM the same code is built as a module exporting
//! `fingerprint(task_index) -> u64` (no imports needed):
//! `cargo build --release -p sim-wasm --example wasm_determinism --target wasm32-unknown-unknown`
//! and run with node (see docs/creatures.md). Equal hashes = identical bits.

use sim::episode::run_episode;
use sim::episode::SineBrain;
use sim::files::{CreatureDef, TaskDef};
use sim::model::LoadedTask;
use sim::scoring::DeltaTimesTime;

const TASKS: [(&str, &str, &str); 4] = [
    (
        "quadbot-stand",
        include_str!("../../../web/public/creatures/quadbot-stand.task.json"),
        include_str!("../../../web/public/creatures/quadbot.creature.json"),
    ),
    (
        "spiderbot-stand",
        include_str!("../../../web/public/creatures/spiderbot-stand.task.json"),
        include_str!("../../../web/public/creatures/spiderbot.creature.json"),
    ),
    (
        "spider-walk",
        include_str!("../../../web/public/creatures/spider-walk.task.json"),
        include_str!("../../../web/public/creatures/spider.creature.json"),
    ),
    (
        "humanoid-arm",
        include_str!("../../../web/public/creatures/humanoid-arm.task.json"),
        include_str!("../../../web/public/creatures/humanoid.creature.json"),
    ),
];

/// FNV-1a over the bits of every recorded pose float and the fitness; 0 if loading fails.
#[no_mangle]
pub extern "C" fn fingerprint(index: u32) -> u64 {
    let Some((name, task, creature)) = TASKS.get(index as usize) else {
        return 0;
    };
    let (Ok(t), Ok(c)) = (
        TaskDef::from_json(task, &format!("{name}.task.json")),
        CreatureDef::from_json(creature, "creature.json"),
    ) else {
        return 0;
    };
    let Ok(task) = LoadedTask::new(t, c) else {
        return 0;
    };
    let slot = task
        .slot_index(&format!("{}.x", task.creature().parts[0].name))
        .unwrap_or(0);
    let mut brain = SineBrain::new(&task, 0.5, 1.3);
    let mut scorer = DeltaTimesTime::new(slot);
    let r = run_episode(&task, &mut brain, &mut scorer, 11, true);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bits: u64| {
        for k in 0..8 {
            h ^= (bits >> (8 * k)) & 0xff;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for v in &r.poses {
        eat(v.to_bits() as u64);
    }
    eat(r.fitness.to_bits());
    h
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    for (i, (name, _, _)) in TASKS.iter().enumerate() {
        println!("{name} {:016x}", fingerprint(i as u32));
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
