world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
          position: [0.6702262807736873, -0.4332201317093524, 0.3573622517316049]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.04034936654242896, 0.9991856327127732]
          position: [0.82257718612038, -0.1089362611283489, 0.4073622517316048]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.7766516921472322, 0.6299302731928675]
          position: [1.070263056914211, -0.6857035295933646, 0.4073622517316048]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.9010984253488624, 0.4336146074958738]
          position: [0.6343998487514968, -0.7496701196720871, 0.4573622517316048]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.7008018392144297, -0.1185537114062556, 0.4573622517316048]
          orientation: [0, 0, -0.6210713206267446, 0.7837540524264939]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1063747569948799, 0.9943261090177007]
          position: [0.3527343122780399, -0.5302473882237113, 0.4573622517316048]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.03556439491847484, 0.9993673868073156]
          position: [0.9728121856410152, -0.414913504453739, 0.4573622517316048]
      id: Object5
    - primitive_poses:
        - position: [1.746828640790638, -0.2024631503024633, -0.09263774826839521]
          orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.050563738718927, 0.3678132617496839, -0.09263774826839521]
          orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.669639862469916, -1.517630187549029, -0.09263774826839521]
          orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
    - primitive_poses:
        - position: [-0.0266250396017956, -0.9473537754968822, -0.09263774826839521]
          orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.8601018005944213, -0.5749084628996728, 0.2573622517316048]
          orientation: [0, 0, -0.3364315168287833, 0.9417079348100897]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
name: ""
robot_model_name: panda