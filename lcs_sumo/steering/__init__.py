"""Steering variants (one module each) behind lcs_sumo.steering.base.SteeringVariant."""
