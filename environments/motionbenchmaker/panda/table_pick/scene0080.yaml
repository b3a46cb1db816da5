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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3966565660787065, -0.8602312525492763, 0.3347269902748072]
          orientation: [0, 0, -0.5805354855736174, 0.8142349476593377]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.6976124986118419, 0.7164752625042564]
          position: [0.8085454773638787, -0.7545060443890502, 0.3847269902748071]
    - primitive_poses:
        - position: [0.6092947503340308, -1.460930028743437, 0.3847269902748071]
          orientation: [0, 0, -0.7734693695472337, 0.6338336803706512]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.3034495071170772, 0.9528475201365657]
          position: [0.2641255942385458, -1.0814391668981, 0.4347269902748072]
    - primitive_poses:
        - position: [0.5976806986641455, -0.6657845740571636, 0.4347269902748072]
          orientation: [-0, -0, -0.9524832310529905, 0.3045910283689515]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.02060151403486621, -0.7249173469884822, 0.4347269902748072]
          orientation: [0, 0, 0.1393619934914611, 0.9902415032556887]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6050696316643547, -1.021745935658825, 0.4347269902748072]
          orientation: [-0, -0, -0.9453018181318311, 0.3261969844076649]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.5805354855736173, 0.8142349476593377]
          position: [1.391646739486176, -1.254243426566926, -0.1152730097251929]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.098285349504528, -0.4033973212881656, -0.1152730097251929]
          orientation: [0, 0, -0.5805354855736173, 0.8142349476593377]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - position: [-0.2155070149292607, -1.808370496532261, -0.1152730097251929]
          orientation: [0, 0, -0.5805354855736173, 0.8142349476593377]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.5088684049109086, -0.9575243912535003, -0.1152730097251929]
          orientation: [0, 0, -0.5805354855736173, 0.8142349476593377]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.4413891672876337, -1.105883908910213, 0.2347269902748071]
          orientation: [0, 0, -0.5805354855736173, 0.8142349476593377]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]