world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.595911987351583, 1.177492294280622, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.160579833934802, 1.052619105221792, 0.6799999999999999]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.07811859514260777, 0.8642457438367795, 0.6799999999999999]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.3001824650807701, 1.230709702822538, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.1446963950387344, 1.055477377369571, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1607311838480568, 0.907227473124708, 0.08000000000000007]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
    - primitive_poses:
        - position: [0.3714912593615645, 1.217877472855327, 0.3800000000000001]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.3621340083834385, 1.016348831078722, 0.3800000000000001]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3082327750995664, 0.8228360116192327, 0.3800000000000001]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.2193436846993109, 1.346863135662569, 0]
    - primitive_poses:
        - position: [0.2193436846993109, 1.346863135662569, 0.3]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.2193436846993109, 1.346863135662569, 0.6000000000000001]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
          position: [0.2193436846993109, 1.346863135662569, 0.9000000000000001]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.7114393804458223, 1.258309049208262, 0.12]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      id: side_left
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.2727520110472006, 1.435417222116876, 0.12]
          orientation: [0, 0, 0.6414404988349999, 0.7671727878739617]
      id: side_right
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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