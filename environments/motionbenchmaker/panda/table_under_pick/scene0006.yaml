robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6835490240616799, 0.7299046045233066]
          position: [0.07760115485257421, -0.9100711632615506, 0.3895683408605268]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.4339195237162594, -0.808299289922831, 0.4395683408605268]
          orientation: [-0, -0, -0.9914622336966255, 0.1303941684021871]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - position: [0.07419380000838594, -1.433672833916087, 0.4395683408605268]
          orientation: [0, 0, -0.2006333641622322, 0.9796663989261575]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.3267028171336225, 0.9451271180518285]
          position: [-0.04193820204673371, -1.139005024344462, 0.4895683408605268]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.3107737534723563, -0.5705086064110743, 0.4895683408605268]
          orientation: [-0, -0, -0.9101179389818725, 0.4143492936441289]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9563331845946152, 0.2922787026848199]
          position: [-0.1569946892101334, -0.6744908988568274, 0.4895683408605268]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9984287016450646, 0.05603684262474454]
          position: [0.3362389754932054, -1.116763335754963, 0.4895683408605268]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9739151116791085, -1.476271287766028, -0.06043165913947324]
          orientation: [0, 0, -0.6835490240616799, 0.7299046045233067]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.6835490240616799, 0.7299046045233067]
          position: [0.9149457946113239, -0.5782052436219686, -0.06043165913947324]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.6835490240616799, 0.7299046045233067]
          position: [-0.7224318605930031, -1.587657775560732, -0.06043165913947324]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6835490240616799, 0.7299046045233067]
          position: [-0.7814011776607876, -0.6895917314166727, -0.06043165913947324]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6835490240616799, 0.7299046045233067]
          position: [0.09625696700916038, -1.08293150959135, 0.2895683408605267]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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