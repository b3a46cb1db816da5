robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
          position: [0.1229300348837318, -0.6002512830257968, -0.3774896494842397]
    - primitive_poses:
        - position: [0.1824683591931295, -0.5727627290210842, -0.4874896494842398]
          orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
          position: [0.3291797599001332, -0.8905295694915601, -0.1274896494842397]
    - id: side_cap
      primitive_poses:
        - position: [0.2243859022522734, -0.6635532548697917, 0.4225103505157604]
          orientation: [0.2063504003005658, 0.3225528384836869, -0.497827075398754, 0.7781692500233071]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [0.03575695848612578, -0.2549958885506082, -0.2274896494842397]
          orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
          position: [-0.1352984812773465, -0.7194741297280879, -0.1274896494842397]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - position: [0.5002351996636055, -0.4260513283140805, -0.1274896494842397]
          orientation: [0, 0, -0.5388991414952156, 0.8423702958294051]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda