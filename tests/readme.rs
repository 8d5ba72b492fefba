//! The README's scenario table is the schema's (`scenario::schema`): a
//! field's range, unit and meaning are written once. Run with
//! `MOORLAB_WRITE_README=1` to rewrite the table from the schema.

use moorlab::scenario::schema;

const START: &str = "<!-- scenario table: generated from src/scenario/schema.rs -->\n";
const END: &str = "<!-- end of scenario table -->";

#[test]
fn the_readme_scenario_table_is_the_schema() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let readme = std::fs::read_to_string(path).unwrap();
    let from = readme
        .find(START)
        .expect("the README marks its scenario table")
        + START.len();
    let to = from + readme[from..].find(END).expect("the table's end is marked");
    let table = schema::markdown_table();
    if std::env::var_os("MOORLAB_WRITE_README").is_some() {
        let updated = format!("{}{table}{}", &readme[..from], &readme[to..]);
        std::fs::write(path, updated).unwrap();
        return;
    }
    assert!(
        readme[from..to] == table,
        "README.md's scenario table differs from the schema; rerun with MOORLAB_WRITE_README=1 to regenerate it.\nThe schema's table:\n{table}"
    );
}
