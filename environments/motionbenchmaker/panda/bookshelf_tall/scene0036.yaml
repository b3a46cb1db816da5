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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8508131714887165, -0.7615525546193642, 0.6799999999999999]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
          position: [0.7704303255898101, -0.5061312790921264, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
          position: [0.6395387559192413, -0.3352580930435377, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.8803809716403831, -0.7120581143279925, 0.08000000000000007]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
    - primitive_poses:
        - position: [0.6901627489569039, -0.6404936178055984, 0.08000000000000007]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5912260266377783, -0.4161302405306342, 0.08000000000000007]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [1.055326371685074, -0.4192116863777526, 0.3800000000000001]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
    - primitive_poses:
        - position: [0.6402597745929122, -0.7240277249204705, 0.3800000000000001]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5984697426432133, -0.4040047639148689, 0.3800000000000001]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
    - primitive_poses:
        - position: [1.040700707436671, -0.6386823142435886, 0]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
          position: [1.040700707436671, -0.6386823142435886, 0.3]
    - primitive_poses:
        - position: [1.040700707436671, -0.6386823142435886, 0.6000000000000001]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.040700707436671, -0.6386823142435886, 0.9000000000000001]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
    - primitive_poses:
        - orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
          position: [0.7842750437707618, -1.067921034553742, 0.12]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.29712637110258, -0.2094435939334353, 0.12]
          orientation: [0, 0, -0.26600992404391, 0.9639702901594807]
robot_model_name: panda