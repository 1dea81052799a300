# No controller: the box of free_box.yaml dropped from 0.2 m (lowest contact point above the ground), moving
# forward at 0.5 m/s; friction stops it.
format: bioloco-composition/1
name: drop_box
components: []
initial_state: {pelvis_vx_mps: 0.5, joints_deg: {}, contact_clearance_m: 0.2}
