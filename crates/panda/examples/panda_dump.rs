//! Prints every quantity of the Panda model as JSON, for the cross-tool test against Pinocchio
//! (`tests/test_panda_pinocchio.py`).
//!
//! Input (stdin): `{"hand": true, "configs": [{"q": [7], "dq": [7], "ddq": [7], "tau": [7]}, ...]}`
//! (`hand` defaults to true: [`Panda::gaz2019`]; false: [`Panda::gaz2019_without_hand`]).
//! Output (stdout): `{"results": [{...}, ...]}`, one object per configuration; matrices as lists
//! of rows.

use std::io::Read;

use panda::{
    CartesianInertia, Data, Panda, Vector7, cartesian_inertia, compute_all_terms, coriolis_matrix,
    forward_dynamics, friction, rnea,
};
use serde_json::{Value, json};

fn vector7(v: &Value, key: &str) -> Result<Vector7, String> {
    let a = v[key]
        .as_array()
        .ok_or_else(|| format!("missing array {key}"))?;
    if a.len() != 7 {
        return Err(format!("{key} must have 7 elements"));
    }
    let mut out = Vector7::zeros();
    for (i, x) in a.iter().enumerate() {
        out[i] = x
            .as_f64()
            .ok_or_else(|| format!("{key}[{i}] is not a number"))?;
    }
    Ok(out)
}

fn matrix<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Value {
    Value::from(
        (0..m.nrows())
            .map(|r| Value::from((0..m.ncols()).map(|c| m[(r, c)]).collect::<Vec<_>>()))
            .collect::<Vec<_>>(),
    )
}

fn vector<R: nalgebra::Dim, S: nalgebra::RawStorage<f64, R>>(
    v: &nalgebra::Matrix<f64, R, nalgebra::U1, S>,
) -> Value {
    Value::from(v.iter().copied().collect::<Vec<_>>())
}

fn run() -> Result<Value, String> {
    let mut input = String::new();
    std::io::stdin()
        .read_to_string(&mut input)
        .map_err(|e| e.to_string())?;
    let input: Value = serde_json::from_str(&input).map_err(|e| e.to_string())?;
    let model = if input["hand"].as_bool().unwrap_or(true) {
        Panda::gaz2019()
    } else {
        Panda::gaz2019_without_hand()
    };
    let mut data = Data::new(&model);
    let configs = input["configs"].as_array().ok_or("missing array configs")?;
    let mut results = Vec::with_capacity(configs.len());
    for c in configs {
        let q = vector7(c, "q")?;
        let dq = vector7(c, "dq")?;
        let ddq = vector7(c, "ddq")?;
        let tau = vector7(c, "tau")?;
        let e = |e: panda::PandaError| e.to_string();
        compute_all_terms(&model, &mut data, &q, &dq).map_err(e)?;
        let lambda_pinv = cartesian_inertia(&data, CartesianInertia::Pseudoinverse).map_err(e)?;
        let lambda_dc =
            cartesian_inertia(&data, CartesianInertia::DynamicallyConsistent).map_err(e)?;
        let mut r = json!({
            "tcp": matrix(&data.tcp.to_homogeneous()),
            "flange_rotation": matrix(&data.rotations[7]),
            "flange_position": vector(&data.positions[7]),
            "pose": vector(&data.pose),
            "jacobian": matrix(&data.jacobian),
            "twist": vector(&data.twist),
            "jdot_qdot": vector(&data.jdot_qdot),
            "mass": matrix(&data.mass),
            "coriolis": vector(&data.coriolis),
            "gravity": vector(&data.gravity),
            "cartesian_inertia_pseudoinverse": matrix(&lambda_pinv),
            "cartesian_inertia_dynamically_consistent": matrix(&lambda_dc),
            "friction": vector(&friction(&model, &dq)),
        });
        r["rnea"] = vector(&rnea(&model, &mut data, &q, &dq, &ddq).map_err(e)?);
        r["forward_dynamics"] =
            vector(&forward_dynamics(&model, &mut data, &q, &dq, &tau).map_err(e)?);
        r["coriolis_matrix"] = matrix(&coriolis_matrix(&model, &mut data, &q, &dq).map_err(e)?);
        results.push(r);
    }
    Ok(json!({ "results": results }))
}

fn main() {
    match run() {
        Ok(v) => println!("{v}"),
        Err(e) => {
            eprintln!("panda_dump: {e}");
            std::process::exit(1);
        }
    }
}
