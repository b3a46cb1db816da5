world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
          position: [0.4849213476485266, 0.6701871439204948, 0.387557308171015]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [0.1508809280546071, 1.035109414522725, 0.4375573081710149]
          orientation: [0, 0, -0.3355436798683812, 0.9420246487753838]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, -0.2416697622838313, 0.9703585553792353]
          position: [0.7725887971483922, 1.016925080564722, 0.4375573081710149]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.7896040770331423, 0.7794174402325169, 0.4875573081710149]
          orientation: [0, 0, 0.2162271221063088, 0.976343091164998]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.1173662484226238, 0.6690676507596423, 0.4875573081710149]
          orientation: [0, 0, 0.9015785199699425, 0.4326155017204167]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8933937912589794, 0.4492744525787184]
          position: [0.5069782370784213, 0.393772247656711, 0.4875573081710149]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.03594926114771289, 0.9993536164055912]
          position: [0.4889926095707449, 0.9743998839311777, 0.4875573081710149]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [0.3663738528590249, 1.762156295473904, -0.06244269182898513]
          orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
          position: [-0.2699069626086594, 1.125644925687174, -0.06244269182898513]
    - primitive_poses:
        - position: [1.568673106900625, 0.5602925329238334, -0.06244269182898513]
          orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
          position: [0.932392291432941, -0.07621883686289638, -0.06244269182898513]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.649383072145983, 0.8429687293055036, 0.2875573081710149]
          orientation: [0, 0, 0.3827671068332659, 0.9238448689723244]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world