//! File formats: round trips, and malformed or hostile files that must fail
//! with a clear error (never a panic, a huge allocation or a hang).

use neat::binary::ByteWriter;
use neat::experiments::xor;
use neat::{Genome, NeatConfig, NeatError, Network, Population, Rng};
use serde_json::{json, Value};

fn grown_population(cfg: NeatConfig, generations: usize) -> Population {
    let mut pop = Population::new(cfg, 3, 2, 5).expect("pop");
    let mut rng = Rng::seed_from_u64(8);
    for _ in 0..generations {
        let f: Vec<f64> = (0..pop.size()).map(|_| rng.next_f64()).collect();
        pop.advance(&f).expect("advance");
    }
    pop
}

fn sample_genome() -> Genome {
    let cfg = NeatConfig {
        population_size: 30,
        add_node_prob: 0.3,
        add_connection_prob: 0.3,
        ..NeatConfig::default()
    };
    let pop = grown_population(cfg, 10);
    pop.genomes()
        .iter()
        .max_by_key(|g| g.connections().len())
        .expect("genome")
        .clone()
}

fn expect_format_error(r: Result<impl std::fmt::Debug, NeatError>, fragment: &str) -> String {
    match r {
        Err(e) => {
            let s = e.to_string();
            assert!(s.contains(fragment), "error `{s}` lacks `{fragment}`");
            s
        }
        Ok(v) => panic!("expected an error containing `{fragment}`, got {v:?}"),
    }
}

#[test]
fn genome_round_trips() {
    let g = sample_genome();
    assert!(g.hidden_count() > 0);
    let text = g.to_json();
    assert!(
        text.starts_with(r#"{"format":"creature-farm/genome","version":1,"#),
        "{text}"
    );
    assert_eq!(Genome::from_json(&text).expect("json"), g);
    let bytes = g.to_bytes();
    assert_eq!(&bytes[..4], b"CFGN");
    let back = Genome::from_bytes(&bytes).expect("binary");
    assert_eq!(back, g);
    for (a, b) in back.connections().iter().zip(g.connections()) {
        assert_eq!(
            a.weight.to_bits(),
            b.weight.to_bits(),
            "weights are bit-exact"
        );
    }
    assert!(bytes.len() < text.len() / 3, "binary is compact");
}

#[test]
fn population_round_trips() {
    let pop = grown_population(xor::config(), 8);
    let text = pop.to_json();
    let v: Value = serde_json::from_str(&text).expect("json");
    assert_eq!(v["format"], "creature-farm/population");
    assert_eq!(v["version"], 1);
    assert_eq!(Population::from_json(&text).expect("json"), pop);
    assert_eq!(
        Population::from_bytes(&pop.to_bytes()).expect("binary"),
        pop
    );
}

fn genome_value() -> Value {
    serde_json::from_str(&sample_genome().to_json()).expect("json")
}

#[test]
fn bad_genome_json_files() {
    let mutate = |f: &dyn Fn(&mut Value)| {
        let mut v = genome_value();
        f(&mut v);
        Genome::from_json(&v.to_string())
    };
    expect_format_error(
        mutate(&|v| v["format"] = json!("creature-farm/task")),
        "format: expected \"creature-farm/genome\"",
    );
    expect_format_error(
        mutate(&|v| v["version"] = json!(2)),
        "unsupported version 2",
    );
    expect_format_error(
        mutate(&|v| v["colour"] = json!("red")),
        "unknown field `colour`",
    );
    expect_format_error(
        mutate(&|v| v["connections"][1]["to"] = json!(9999)),
        "connections[1].to: node 9999 does not exist",
    );
    expect_format_error(
        mutate(&|v| v["connections"][0]["from"] = json!(-1)),
        "`connections[0].from`",
    );
    expect_format_error(
        mutate(&|v| {
            let n = v["nodes"].as_array().expect("nodes").len();
            let last = v["nodes"][n - 1].clone();
            v["nodes"].as_array_mut().expect("nodes").push(last);
        }),
        "duplicated or out of order",
    );
    expect_format_error(
        mutate(&|v| v["connections"][0]["weight"] = json!("NaN")),
        "invalid type: string",
    );
    expect_format_error(
        mutate(&|v| v["nodes"][0]["kind"] = json!("output")),
        "nodes[0].kind",
    );
    expect_format_error(mutate(&|v| v["outputs"] = json!(0)), "outputs");
    expect_format_error(mutate(&|v| v["inputs"] = json!(4_000_000_000u64)), "inputs");
    // Weights beyond f32 and JSON syntax errors.
    let text = genome_value()
        .to_string()
        .replacen("\"weight\":", "\"weight\":1e999,\"x\":", 1);
    expect_format_error(Genome::from_json(&text), "line 1");
    expect_format_error(Genome::from_json("{\"format\": "), "line 1, column 11");
    expect_format_error(Genome::from_json(""), "EOF");
}

#[test]
fn truncated_and_corrupted_binary_genomes_never_panic() {
    let bytes = sample_genome().to_bytes();
    for len in 0..bytes.len() {
        let r = Genome::from_bytes(&bytes[..len]);
        assert!(r.is_err(), "prefix of {len} bytes accepted");
    }
    let mut rng = Rng::seed_from_u64(3);
    let mut accepted = 0;
    for _ in 0..3000 {
        let mut b = bytes.clone();
        for _ in 0..1 + rng.below(3) {
            let i = rng.below(b.len());
            b[i] = rng.next_u32() as u8;
        }
        if let Ok(g) = Genome::from_bytes(&b) {
            g.validate().expect("whatever is accepted is valid");
            Network::from_genome(&g).expect("and decodes");
            accepted += 1;
        }
    }
    assert!(accepted < 3000);
    expect_format_error(Genome::from_bytes(b"CFPN\x01"), "wrong magic header");
    expect_format_error(Genome::from_bytes(b"CFGN\x02"), "unsupported version 2");
    let mut trailing = bytes.clone();
    trailing.push(0);
    expect_format_error(Genome::from_bytes(&trailing), "trailing bytes");
}

#[test]
fn hostile_binary_genomes() {
    // Huge node count with nothing behind it: refused before allocating.
    let mut w = ByteWriter::new();
    w.bytes(b"CFGN");
    w.varint(1);
    w.varint(2);
    w.varint(1);
    w.varint(u64::from(u32::MAX));
    expect_format_error(Genome::from_bytes(&w.into_bytes()), "exceeds the limit");
    let mut w = ByteWriter::new();
    w.bytes(b"CFGN");
    w.varint(1);
    w.varint(2);
    w.varint(1);
    w.varint(10_000);
    expect_format_error(Genome::from_bytes(&w.into_bytes()), "needs at least");

    // A NaN weight.
    let g = sample_genome();
    let mut bytes = g.to_bytes();
    let w0 = g.connections()[0].weight.to_le_bytes();
    let pos = bytes
        .windows(4)
        .position(|s| s == w0)
        .expect("weight bytes");
    bytes[pos..pos + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    expect_format_error(Genome::from_bytes(&bytes), "weight must be a finite number");

    // A dangling reference: connection to node 500.
    let mut w = ByteWriter::new();
    w.bytes(b"CFGN");
    w.varint(1);
    w.varint(1); // inputs
    w.varint(1); // outputs
    w.varint(3);
    w.varint(0);
    w.u8(0x06); // input, identity
    w.varint(1);
    w.u8(0x16); // bias, identity
    w.varint(1);
    w.u8(0x30); // output, sigmoid
    w.varint(1);
    w.varint(0);
    w.varint(0);
    w.varint(500);
    w.f32(1.0);
    w.u8(1);
    expect_format_error(
        Genome::from_bytes(&w.into_bytes()),
        "genome.connections[0].to at byte 24: node 500 does not exist",
    );
}

fn population_value(recurrent: bool) -> Value {
    let cfg = NeatConfig {
        population_size: 20,
        allow_recurrent: recurrent,
        add_node_prob: 0.3,
        ..NeatConfig::default()
    };
    serde_json::from_str(&grown_population(cfg, 5).to_json()).expect("json")
}

#[test]
fn bad_population_files() {
    let check = |recurrent: bool, f: &dyn Fn(&mut Value), fragment: &str| {
        let mut v = population_value(recurrent);
        f(&mut v);
        expect_format_error(Population::from_json(&v.to_string()), fragment);
    };
    // A cycle in a feed-forward run.
    check(
        false,
        &|v| {
            let g = &mut v["genomes"][0];
            let out = g["nodes"][4]["id"].clone(); // first output (3 inputs + bias)
            let innov = 100_000;
            g["connections"].as_array_mut().expect("conns").push(json!({
                "innovation": innov, "from": out, "to": out, "weight": 1.0, "enabled": false
            }));
        },
        "genomes[0].connections: the connections form a cycle",
    );
    check(
        true,
        &|v| v["genomes"].as_array_mut().expect("g").truncate(19),
        "has 19 genomes",
    );
    check(
        true,
        &|v| v["species"][0]["members"] = json!([0, 0]),
        "member indices must increase",
    );
    check(
        true,
        &|v| v["species"][0]["members"] = json!([999]),
        "out of range",
    );
    check(
        true,
        &|v| {
            let species = v["species"].as_array_mut().expect("species");
            let sp = species
                .iter_mut()
                .find(|s| s["members"].as_array().expect("m").len() > 1)
                .expect("a species with two members");
            sp["members"].as_array_mut().expect("m").remove(0);
        },
        "belongs to no species",
    );
    check(
        true,
        &|v| v["rng"][0] = json!("xyz"),
        "rng[0]: expected 16 hexadecimal digits",
    );
    check(
        true,
        &|v| {
            v["rng"] = json!([
                "0000000000000000",
                "0000000000000000",
                "0000000000000000",
                "0000000000000000"
            ])
        },
        "all-zero",
    );
    check(
        true,
        &|v| v["config"]["add_node_prob"] = json!(7),
        "config.add_node_prob",
    );
    check(
        true,
        &|v| v["inputs"] = json!(4),
        "has 3 inputs and 2 outputs",
    );
    check(
        true,
        &|v| v["compatibility_threshold"] = json!(-1.0),
        "compatibility_threshold",
    );
    check(
        true,
        &|v| v["genomes"][3]["connections"][0]["weight"] = json!(null),
        "`genomes[3].connections[0].weight`",
    );
}

#[test]
fn loading_raises_counters_above_ids_present() {
    let mut v = population_value(true);
    v["next_node_id"] = json!(0);
    v["next_innovation"] = json!(0);
    let pop = Population::from_json(&v.to_string()).expect("loads");
    let max_node = pop
        .genomes()
        .iter()
        .map(|g| g.max_node_id())
        .max()
        .expect("max");
    let max_innov = pop
        .genomes()
        .iter()
        .filter_map(|g| g.max_innovation())
        .max()
        .expect("max");
    assert_eq!(pop.tracker().next_node_id(), max_node + 1);
    assert!(pop.tracker().next_innovation() > max_innov);
}

#[test]
fn truncated_and_corrupted_binary_populations_never_panic() {
    let pop = grown_population(xor::config(), 5);
    let bytes = pop.to_bytes();
    // Every prefix (stepping to keep the test fast) fails cleanly.
    for len in (0..bytes.len()).step_by(7) {
        assert!(Population::from_bytes(&bytes[..len]).is_err());
    }
    let mut rng = Rng::seed_from_u64(4);
    for _ in 0..300 {
        let mut b = bytes.clone();
        let i = rng.below(b.len());
        b[i] ^= 1 << rng.below(8);
        if let Ok(p) = Population::from_bytes(&b) {
            for g in p.genomes() {
                g.validate().expect("accepted genomes are valid");
            }
        }
    }
}
