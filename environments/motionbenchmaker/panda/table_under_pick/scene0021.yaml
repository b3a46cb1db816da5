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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8891022656431345, 0.2080792957685557, 0.3193774755982001]
          orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.7141046548156327, 0.6718247732885889, 0.3693774755982]
          orientation: [0, 0, -0.03462671938529794, 0.999400315341461]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.631992205402876, 0.7749747430142538]
          position: [1.323751268721605, 0.1444373568111295, 0.3693774755982]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.033197020683666, 0.09491580553623663, 0.4193774755982]
          orientation: [0, 0, 0.005871862761576511, 0.9999827604652538]
      id: Object2
    - primitive_poses:
        - position: [0.7937669501576063, 0.4996485140461454, 0.4193774755982]
          orientation: [0, 0, 0.5571927982818182, 0.830383155864133]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6979589940763503, -0.02149242307850407, 0.4193774755982]
          orientation: [0, 0, -0.5858241540066937, 0.8104381904762026]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.4657248566648213, 0.8849295779238774]
          position: [1.022398586470827, 0.4582307511681487, 0.4193774755982]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
          position: [1.540194136897878, 1.086879549175336, -0.1306225244018]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
          position: [0.6407061594447512, 1.056525333367912, -0.1306225244018]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
          position: [1.597529877867456, -0.6121532971250138, -0.1306225244018]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
          position: [0.6980419004143298, -0.6425075129324377, -0.1306225244018]
    - primitive_poses:
        - position: [1.119118018656104, 0.2221860181214493, 0.2193774755982]
          orientation: [0, 0, 0.01686585220157105, 0.9998577613988476]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]