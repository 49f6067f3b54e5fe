//! Continuous Lyapunov equations `A P + P Aᵀ + Q = 0` (RESPONSE.md section 4).
