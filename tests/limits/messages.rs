//! One-line errors: user text quoted, escaped and truncated; the file always named.

use super::{apart_within, discard, refused, write};
use serde_json::json;

fn square(x: i64) -> serde_json::Value {
    json!([[x, 0], [x + 1, 0], [x + 1, 1], [x, 1]])
}

/// A newline in a part name or a contact type split the one-line error in two; a 50 MB
/// part name gave a 52 MB error line. (5 MB here: the same defect, a faster test.)
#[test]
fn errors_quote_and_truncate_user_text() {
    // planar assembly: two parts named "a\nb"
    let f = write(
        "newline_name.json",
        &json!({"parts": [{"name": "a\nb", "polygon": square(0)},
                          {"name": "a\nb", "polygon": square(5)}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("newline_name.json"),
        &["two parts are named \"a\\nb\""],
    );
    // a 5 MB name, and an escape sequence for the terminal
    let huge = "x".repeat(5_000_000);
    let f = write(
        "huge_name.json",
        &json!({"parts": [{"name": huge, "polygon": square(0)},
                          {"name": huge, "polygon": square(5)}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("huge_name.json"),
        &["(5000000 characters)"],
    );
    discard(&f);
    let f = write(
        "escape_name.json",
        &json!({"parts": [{"name": "\u{1b}[2J", "polygon": [[0, 0], [1, 1], [2, 2]]},
                          {"name": "B", "polygon": square(5)}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("escape_name.json"),
        &["part \"\\u{1b}[2J\"", "zero area"],
    );
    // relational model: a contact type with a newline, a part name beyond the limit
    let f = write(
        "contact_type.json",
        &json!({"parts": [{"name": "a"}, {"name": "b"}],
                "contacts": [{"name": "C1", "type": "pla\nnar", "normal": [0, 0, 1],
                              "back": "a", "forward": "b"}]})
        .to_string(),
    );
    refused(
        &["andor", &f],
        10,
        Some("contact_type.json"),
        &["contact 'C1'", "unknown contact type 'pla\\nnar'"],
    );
    let f = write(
        "relational_huge.json",
        &json!({"parts": [{"name": huge}, {"name": huge}], "contacts": []}).to_string(),
    );
    refused(
        &["andor", &f],
        10,
        Some("relational_huge.json"),
        &["(5000000 characters)", "name already used"],
    );
    discard(&f);
    // contact model: an unknown part with a newline
    let f = write(
        "contact_model.json",
        &json!({"dimension": 2, "parts": ["A", "B"],
                "contacts": [{"parts": ["A", "C\nD"], "point": [0, 0], "normal": [0, 1]}]})
        .to_string(),
    );
    refused(
        &["partition", &f, "--motion", "infinitesimal"],
        10,
        Some("contact_model.json"),
        &["contact 0", "unknown part \"C\\nD\""],
    );
    // OBJ: a part name with a control character, twice
    let tet =
        |o: &str, x: i64| format!("o {o}\nv {x} 0 0\nv {} 0 0\nv {x} 1 0\nv {x} 0 1\n", x + 1);
    let f = write(
        "control.obj",
        &format!("{}{}", tet("A\u{7}", 0), tet("A\u{7}", 5)),
    );
    refused(
        &["partition", &f],
        10,
        Some("control.obj"),
        &["\"A\\u{7}\""],
    );
    // a number's text, a DIMACS literal, a JSON value that is not a number
    let f = write(
        "number.json",
        &json!({"parts": [{"name": "A", "polygon": [[0, 0], [format!("1\n{}", "9".repeat(300)), 0], [0, 1]]},
                          {"name": "B", "polygon": square(5)}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("number.json"),
        &["'1\\n999", "characters)"],
    );
    let f = write(
        "value.json",
        &json!({"parts": [{"name": "A", "polygon": [[0, 0], [{"k": "v".repeat(100_000)}, 0], [0, 1]]},
                          {"name": "B", "polygon": square(5)}]})
        .to_string(),
    );
    refused(
        &["partition", &f],
        10,
        Some("value.json"),
        &["found an object"],
    );
    let f = write(
        "literal.cnf",
        &format!("p cnf 1 1\n1 {} 0\n", "y".repeat(100_000)),
    );
    refused(
        &["gadget", "--cnf", &f],
        10,
        Some("literal.cnf"),
        &["line 2", "(100000 characters) is not an integer literal"],
    );
}

/// A multi-line usage error (clap's) is printed as one line too.
#[test]
fn usage_errors_are_one_line() {
    for args in [
        &["partition", "--no-such-flag", "x.json"][..],
        &["partition"][..],
        &["arrangement", "x.json", "--max-faces", "many"][..],
    ] {
        let (code, err) = apart_within(args, 10);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
}

/// Every reader's errors name the file: assemblies (planar, polyhedral JSON and OBJ),
/// contact models, relational models and oracle tables, rows, DIMACS, for every
/// subcommand that reads them.
#[test]
fn every_error_names_the_file() {
    let bad_json = write("bad_syntax.json", "{\"parts\": [");
    let bad_obj = write("bad_syntax.obj", "o A\nv 0 0\n");
    let bad_cnf = write("bad_syntax.cnf", "p cnf 1 1\n2 0\n");
    let bad_contacts = write(
        "bad_contacts.json",
        r#"{"dimension": 4, "parts": ["A", "B"], "contacts": []}"#,
    );
    let bad_oracle = write("bad_oracle.json", r#"{"nonsense": 1}"#);
    let svg = super::temp("x.svg");
    let svg = svg.to_str().unwrap();
    for (args, file) in [
        (vec!["partition", &bad_json], "bad_syntax.json"),
        (vec!["partition", &bad_obj], "bad_syntax.obj"),
        (
            vec!["partition", &bad_json, "--motion", "infinitesimal"],
            "bad_syntax.json",
        ),
        (
            vec!["partition", &bad_contacts, "--motion", "infinitesimal"],
            "bad_contacts.json",
        ),
        (vec!["sequence", &bad_json], "bad_syntax.json"),
        (vec!["sequence", &bad_obj, "--count"], "bad_syntax.obj"),
        (vec!["render", &bad_json, "-o", svg], "bad_syntax.json"),
        (vec!["render", &bad_obj, "-o", svg], "bad_syntax.obj"),
        (vec!["andor", &bad_json], "bad_syntax.json"),
        (
            vec![
                "andor",
                "fixtures/relational/fig3_cap_stick.json",
                "--oracle",
                &bad_oracle,
            ],
            "bad_oracle.json",
        ),
        (vec!["arrangement", &bad_json], "bad_syntax.json"),
        (vec!["gadget", "--cnf", &bad_cnf], "bad_syntax.cnf"),
        (
            vec!["gadget", "verify", "--cnf", &bad_cnf],
            "bad_syntax.cnf",
        ),
    ] {
        refused(&args, 20, Some(file), &[]);
    }
}
