world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
          position: [0.8715917276785626, 0.3002053095438192, 0.3341209135888051]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2170114950575019, 0.9761690483788696]
          position: [0.8523590521524083, 0.6077725167012384, 0.384120913588805]
    - primitive_poses:
        - orientation: [0, 0, -0.04469893723770996, 0.999000503007791]
          position: [1.395378821375623, 0.4406139982466155, 0.384120913588805]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.70183147084443, 0.7123430258887525]
          position: [1.103724098563377, 0.1556590844688077, 0.4341209135888051]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.7586904134020046, 0.4717538225898453, 0.4341209135888051]
          orientation: [0, 0, 0.695994654513227, 0.71804696287152]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.7146890764743259, 0.03176343556495942, 0.4341209135888051]
          orientation: [0, 0, -0.4478626662841998, 0.8941023611135402]
    - primitive_poses:
        - orientation: [0, 0, 0.7246300442110908, 0.6891380841505079]
          position: [1.062973849622587, 0.552361796733289, 0.4341209135888051]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.413005988865044, 1.250807169589403, -0.115879086411195]
          orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
          position: [0.5242447630598875, 1.109020415958059, -0.115879086411195]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
          position: [1.680825412390917, -0.4279640347092264, -0.115879086411195]
    - primitive_poses:
        - position: [0.7920641865857598, -0.5697507883405706, -0.115879086411195]
          orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [1.102535087725402, 0.340528190624416, 0.234120913588805]
          orientation: [0, 0, 0.07901748820090197, 0.9968732299336863]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
robot_model_name: panda
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""