robot_model_name: panda
name: ""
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.140387164494614, 0.5166591335243179, 0.6799999999999999]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8672872168889347, 0.6370749418333881, 0.6799999999999999]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
    - primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [0.7526104850878751, 0.4038690067114553, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.297000661456941, 0.1670769238755406, 0.08000000000000007]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.028241397040924, 0.2778037484746516, 0.08000000000000007]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8380243697519556, 0.2132138261893212, 0.08000000000000007]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9905995268945968, 0.8510051148472449, 0.3800000000000001]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
    - primitive_poses:
        - position: [0.9997967218554206, 0.3412960565895908, 0.3800000000000001]
          orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [0.7163032045902962, 0.484911698362321, 0.3800000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.239159203165873, 0.5407766182757155, 0]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.239159203165873, 0.5407766182757155, 0.3]
    - primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.239159203165873, 0.5407766182757155, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.239159203165873, 0.5407766182757155, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.443583061107799, 0.08447530740302128, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.2090423142029042, 0.9779065961904001]
          position: [1.034735345223947, 0.9970779291484099, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]