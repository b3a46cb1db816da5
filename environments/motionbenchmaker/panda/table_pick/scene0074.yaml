world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
          position: [0.3226553357309896, 0.7915165983345789, 0.2980596050426841]
    - primitive_poses:
        - orientation: [0, 0, 0.5120576963616553, 0.8589510554139826]
          position: [0.04342494988245929, 0.8937746898616045, 0.3480596050426841]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.1054406268075513, 0.9944256001423287]
          position: [0.7033226566441544, 1.105619390406342, 0.3480596050426841]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.7136351587165871, 0.7858772931136694, 0.3980596050426841]
          orientation: [0, 0, 0.3544954057415822, 0.9350577561349411]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.04074575988023343, 0.6574963705935111, 0.3980596050426841]
          orientation: [0, 0, 0.9402635304164335, 0.3404474898847464]
    - primitive_poses:
        - orientation: [0, 0, 0.9277519052106035, 0.3731975380118355]
          position: [0.3610973581060606, 0.4941298561141131, 0.3980596050426841]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.2080051522644046, 0.9781277302231349]
          position: [0.2429748732304937, 1.035196358120447, 0.3980596050426841]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
          position: [0.03981645910700791, 1.8066753596164, -0.1519403949573159]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
          position: [-0.4762892523123245, 1.069359352303155, -0.1519403949573159]
    - primitive_poses:
        - position: [1.432524472920915, 0.8318090158243274, -0.1519403949573159]
          orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
          position: [0.9164187615015823, 0.09449300851108244, -0.1519403949573159]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4618166354377433, 0.8869754197456446]
          position: [0.4781176103042951, 0.9505841840637411, 0.1980596050426841]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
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