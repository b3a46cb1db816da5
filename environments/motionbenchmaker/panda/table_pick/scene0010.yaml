robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
          position: [0.3389123614904784, 0.7715903775214925, 0.3601807237770431]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - position: [-0.01018215245829962, 0.8691330369772975, 0.410180723777043]
          orientation: [0, 0, 0.5217382558237079, 0.8531056162105811]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.2425242912781654, 0.9701453335145325]
          position: [0.5824281058881823, 1.137387097328907, 0.410180723777043]
    - primitive_poses:
        - orientation: [0, 0, 0.6658784425557165, 0.7460602520839542]
          position: [0.5562097881829575, 0.8482023837090809, 0.4601807237770431]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [0.03700077122209255, 0.8181030056525505, 0.4601807237770431]
          orientation: [0, 0, 0.8211750233080172, 0.5706764241626575]
    - primitive_poses:
        - position: [0.3094815905385251, 0.4673238867862424, 0.4601807237770431]
          orientation: [0, 0, 0.677952975033124, 0.7351052738511242]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9053853665947564, 0.424590788826228]
          position: [0.29043298603757, 1.038850444522629, 0.4601807237770431]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.0193956911931025, 1.776757845096473, -0.08981927622295699]
          orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
          position: [-0.4877692997903412, 1.033263613833873, -0.08981927622295699]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
          position: [1.423773683578012, 0.8187795287944124, -0.08981927622295699]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9166086925945685, 0.075285297531813, -0.08981927622295699]
          orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4671634314411442, 0.8841709836474704]
          position: [0.4680021918938356, 0.9260215713141429, 0.260180723777043]
      id: table_top
name: ""