use aerostab::model::*;
fn main() {
    let case = load_case(
        std::path::Path::new("cases/baseline.json"),
        &["tether.elements=100".to_string()],
    )
    .unwrap();
    let model = Model::from_case(&case);
    let t0 = std::time::Instant::now();
    let mut analyses = vec![];
    let mut seed: Option<aerostab::trim::Trim> = None;
    for u in 0..=20 {
        let t = match &seed {
            Some(s) => aerostab::trim::trim_from(&model, u as f64, &case.settings.trim, s).unwrap(),
            None => aerostab::trim::trim(&model, u as f64, &case.settings.trim).unwrap(),
        };
        seed = Some(t.clone());
        analyses.push(aerostab::analysis::analyze_trim(&model, t, &case.settings).unwrap());
    }
    println!("analyses {:?}", t0.elapsed());
    let t0 = std::time::Instant::now();
    let steps: Vec<&[aerostab::modes::Mode]> = analyses.iter().map(|a| a.blocks[0].modes.as_slice()).collect();
    let b = aerostab::modes::track::track(&steps, &case.settings.tracking);
    println!("track long {:?} {}", t0.elapsed(), b.len());
}
