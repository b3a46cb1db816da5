world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
          position: [0.9075654396158011, 0.06084997609643684, 0.3876031232390569]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5095941865094313, 0.860414879622494]
          position: [0.8579393217565477, 0.4179569853232035, 0.4376031232390568]
    - primitive_poses:
        - orientation: [0, 0, -0.2776125220649922, 0.9606931287319141]
          position: [1.354589751963114, 0.06995832811119485, 0.4376031232390568]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3887749669893845, 0.9213327439326158]
          position: [1.163402896472639, -0.2777383754990059, 0.4876031232390569]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, -0.6676916193781435, 0.7444379768739586]
          position: [0.8172732582805351, 0.2999205543168085, 0.4876031232390569]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.703690822437671, -0.2201148354044659, 0.4876031232390569]
          orientation: [0, 0, 0.4994137663022102, 0.8663636015137302]
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [1.054925615821721, 0.2226426971791688, 0.4876031232390569]
          orientation: [0, 0, 0.1692296140227645, 0.9855766523907241]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
          position: [1.661013330116895, 0.7922469812748463, -0.06239687676094322]
      id: table_leg_left_back
    - primitive_poses:
        - position: [0.7668282512877826, 0.8943892585128949, -0.06239687676094322]
          orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.468077917556137, -0.8967692787356989, -0.06239687676094322]
          orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.5738928387270242, -0.7946270014976503, -0.06239687676094322]
          orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.05683759109607237, 0.9983834374820105]
          position: [1.11745308442196, -0.001190010111402059, 0.2876031232390568]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
name: ""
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