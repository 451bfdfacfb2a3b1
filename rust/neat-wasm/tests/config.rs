//! Config reading: defaults, JSON text, partial overrides, and bad configs that
//! must fail naming the key and the reason.

use neat::{Activation, InitialConnection, NeatConfig};

#[test]
fn defaults_validate_and_round_trip() {
    let cfg = NeatConfig::default();
    cfg.validate().expect("defaults are valid");
    assert_eq!(
        NeatConfig::from_json(&cfg.to_json()).expect("round trip"),
        cfg
    );
    assert_eq!(NeatConfig::from_json("{}").expect("empty object"), cfg);
    assert_eq!(
        cfg.initial_hidden, 1,
        "creatures start with one hidden node"
    );
}

#[test]
fn partial_json_keeps_other_defaults() {
    let cfg = NeatConfig::from_json(
        r#"{"population_size": 77, "initial_connection": "partial",
            "initial_connection_fraction": 0.5, "activation_options": ["tanh", "sin"]}"#,
    )
    .expect("valid");
    assert_eq!(cfg.population_size, 77);
    assert_eq!(cfg.initial_connection, InitialConnection::Partial);
    assert_eq!(
        cfg.activation_options,
        vec![Activation::Tanh, Activation::Sin]
    );
    assert_eq!(cfg.add_node_prob, NeatConfig::default().add_node_prob);
}

#[test]
fn overrides_apply_and_fail_without_change() {
    let mut cfg = NeatConfig::default();
    let over = serde_json::json!({"add_node_prob": 0.2, "allow_recurrent": false});
    cfg.apply_overrides(&over).expect("valid overrides");
    assert_eq!(cfg.add_node_prob, 0.2);
    assert!(!cfg.allow_recurrent);

    let before = cfg.clone();
    let err = cfg
        .apply_overrides(&serde_json::json!({"add_node_prob": 0.1, "add_nod_prob": 0.3}))
        .unwrap_err();
    assert_eq!(err.key, "add_nod_prob");
    assert_eq!(err.message, "unknown key");
    assert_eq!(cfg, before, "a failed override changes nothing");

    let err = cfg
        .apply_overrides(&serde_json::json!({"population_size": "many"}))
        .unwrap_err();
    assert_eq!(err.key, "population_size");
    assert!(
        err.message.contains("invalid type: string \"many\""),
        "{}",
        err.message
    );

    let err = cfg
        .apply_overrides(&serde_json::json!({"weight_mutate_prob": 1.5}))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "NEAT config key `weight_mutate_prob`: must be a probability between 0 and 1, got 1.5"
    );
    let err = cfg.apply_overrides(&serde_json::json!([1, 2])).unwrap_err();
    assert!(err.message.contains("must be a JSON object"));

    let err = cfg
        .apply_overrides(&serde_json::json!({"elitism": -1}))
        .unwrap_err()
        .with_key_prefix("task.neat");
    assert_eq!(err.key, "task.neat.elitism");
}

#[test]
fn bad_json_configs_name_key_and_position() {
    let cases: &[(&str, &str, &str, usize, usize)] = &[
        // (text, key, message fragment, line, column)
        (
            "{\n  \"population_sise\": 10\n}",
            "population_sise",
            "unknown field `population_sise`",
            2,
            19,
        ),
        (
            "{\"population_size\": \"ten\"}",
            "population_size",
            "invalid type: string \"ten\", expected usize",
            1,
            25,
        ),
        (
            "{\"initial_connection\": \"fully\"}",
            "initial_connection",
            "unknown variant `fully`",
            1,
            30,
        ),
        (
            "{\"activation_options\": [\"sigmoid\", \"swish\"]}",
            "activation_options[1]",
            "unknown variant `swish`",
            1,
            42,
        ),
        ("{\"add_node_prob\": 0.1,}", "", "trailing comma", 1, 23),
        (
            "{\"add_node_prob\": 0.1} x",
            "",
            "trailing characters",
            1,
            24,
        ),
    ];
    for &(text, key, fragment, line, column) in cases {
        let err = NeatConfig::from_json(text).unwrap_err();
        assert_eq!(err.key, key, "{text}: {err}");
        assert!(err.message.contains(fragment), "{text}: {err}");
        assert_eq!((err.line, err.column), (line, column), "{text}: {err}");
        assert!(err
            .to_string()
            .contains(&format!("line {line}, column {column}")));
    }
}

#[test]
fn out_of_range_values_are_refused() {
    let cases: &[(&str, &str, &str)] = &[
        (
            "{\"population_size\": 1}",
            "population_size",
            "between 2 and 10000, got 1",
        ),
        (
            "{\"population_size\": 100000}",
            "population_size",
            "got 100000",
        ),
        (
            "{\"add_connection_prob\": -0.1}",
            "add_connection_prob",
            "probability",
        ),
        ("{\"weight_max\": 0}", "weight_max", "between"),
        (
            "{\"survival_threshold\": 0}",
            "survival_threshold",
            "above 0",
        ),
        (
            "{\"stagnation_limit\": 0}",
            "stagnation_limit",
            "at least 1",
        ),
        (
            "{\"activation_options\": []}",
            "activation_options",
            "at least one",
        ),
        (
            "{\"activation_options\": [\"sin\", \"sin\"]}",
            "activation_options[1]",
            "listed twice",
        ),
        (
            "{\"compatibility_threshold\": 0}",
            "compatibility_threshold",
            "between",
        ),
        ("{\"max_nodes\": 1}", "max_nodes", "between 2"),
    ];
    for &(text, key, fragment) in cases {
        let err = NeatConfig::from_json(text).unwrap_err();
        assert_eq!(err.key, key, "{text}: {err}");
        assert!(err.message.contains(fragment), "{text}: {err}");
    }
}

#[test]
fn io_sizes_are_checked_against_limits() {
    let cfg = NeatConfig {
        max_nodes: 50,
        ..NeatConfig::default()
    };
    let err = neat::Population::new(cfg, 31, 60, 1).unwrap_err();
    assert!(err.to_string().contains("max_nodes"), "{err}");
    let err = neat::Population::new(NeatConfig::default(), 2, 0, 1).unwrap_err();
    assert!(err.to_string().contains("outputs"), "{err}");
}
