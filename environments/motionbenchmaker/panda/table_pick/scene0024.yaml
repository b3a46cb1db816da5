fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
          position: [0.6067804871895206, -0.6884535779421221, 0.3978746916823788]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.9658397700051371, -0.3653199227953383, 0.4478746916823787]
          orientation: [0, 0, -0.6845613886099478, 0.7289552148276462]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.6149265559646603, 0.7885843840512196]
          position: [0.8601490009666317, -1.018298732302581, 0.4478746916823787]
    - primitive_poses:
        - position: [0.6026527158237751, -0.9748912301693604, 0.4978746916823787]
          orientation: [0, 0, -0.04963076644279108, 0.9987676341483543]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.7072209896877963, -0.348558879293378, 0.4978746916823787]
          orientation: [0, 0, -0.8071883936788601, 0.5902939073971046]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.2758172439941327, -0.6116581457558488, 0.4978746916823787]
          orientation: [0, 0, -0.1024103078034395, 0.9947422424204195]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.9560446308392948, -0.7531764008402028, 0.4978746916823787]
          orientation: [0, 0, -0.1134700715572229, 0.9935414147688051]
      id: Object5
    - primitive_poses:
        - position: [1.646486431409965, -0.738016154384832, -0.0521253083176213]
          orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
          position: [1.160659475915727, 0.01959335539919935, -0.0521253083176213]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.2154462462623495, -1.655689292540613, -0.0521253083176213]
          orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
          position: [-0.2703807092318878, -0.8980797827565821, -0.0521253083176213]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.6880528610890383, -0.8180479685707072, 0.2978746916823787]
          orientation: [0, 0, -0.4796833703981563, 0.8774416585525587]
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
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
name: ""