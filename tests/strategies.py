"""Hypothesis strategies over physical input ranges (vehicle-pedestrian crashes)."""

import numpy as np
from hypothesis import strategies as st

speed = st.floats(2.0, 30.0)  # m/s, about 7-110 km/h
vehicle_mass = st.floats(500.0, 4000.0)  # kg
pedestrian_mass = st.floats(10.0, 150.0)  # kg
angle = st.floats(0.0, np.radians(85.0))  # rad from vertical
restitution = st.floats(0.0, 1.0)
fraction = st.floats(0.0, 1.0)
ground_drag = st.floats(0.2, 1.2)
height = st.floats(0.0, 1.5)  # m
decel = st.floats(0.1, 1.0)  # g
distance = st.floats(0.0, 2.0)  # m
