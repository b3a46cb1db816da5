name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3526511515397814, 0.8408961990138405, 0.3124340024270226]
          orientation: [0, 0, 0.534638542629528, 0.8450808415382366]
    - primitive_poses:
        - orientation: [0, 0, -0.003631300562902598, 0.9999934068063758]
          position: [-0.06064240212145344, 0.9191058253012008, 0.3624340024270225]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.08232026573407714, 0.9966059270591716]
          position: [0.6208308559639449, 1.335298274582242, 0.3624340024270225]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.6621645089548959, 0.7947694054059211, 0.4124340024270226]
          orientation: [0, 0, 0.7595136358622321, 0.6504913811414663]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.5008940093302858, 0.8655086316247986]
          position: [0.09438026075045898, 0.7970204711324234, 0.4124340024270226]
    - id: Object4
      primitive_poses:
        - position: [0.5643910505556191, 0.5431135706735327, 0.4124340024270226]
          orientation: [0, 0, 0.9232473066192741, 0.3842062087216395]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.19629846792452, 1.094277327772038, 0.4124340024270226]
          orientation: [0, 0, 0.9312673437994271, 0.3643365674383502]
    - primitive_poses:
        - orientation: [0, 0, 0.5346385426295281, 0.8450808415382366]
          position: [-0.1162649239354661, 1.767194029577545, -0.1375659975729775]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.5346385426295281, 0.8450808415382366]
          position: [-0.5017558556584197, 0.9539310084340965, -0.1375659975729775]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.419898560446603, 1.039044491878633, -0.1375659975729775]
          orientation: [0, 0, 0.5346385426295281, 0.8450808415382366]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - position: [1.034407628723649, 0.2257814707351841, -0.1375659975729775]
          orientation: [0, 0, 0.5346385426295281, 0.8450808415382366]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.4590713523940916, 0.9964877501563648, 0.2124340024270225]
          orientation: [0, 0, 0.5346385426295281, 0.8450808415382366]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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