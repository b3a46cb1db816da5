robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
robot_model_name: panda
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8396585543749577, -1.002303180895541, 0.6799999999999999]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [1.065273256177134, -0.3245981105153219, 0.6799999999999999]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
          position: [0.5820529196292383, -0.6715890248015931, 0.6799999999999999]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
          position: [1.23340753186898, -0.4330974075130487, 0.08000000000000007]
    - primitive_poses:
        - position: [0.988346688108579, -0.4358035971931572, 0.08000000000000007]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7192725952837283, -0.47322347703228, 0.08000000000000007]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
          position: [0.7973823604879055, -1.063417888520434, 0.3800000000000001]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9141998058573808, -0.542990754158751, 0.3800000000000001]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - primitive_poses:
        - position: [0.7976199710069479, -0.3599640626844651, 0.3800000000000001]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.128159818907237, -0.7610216868708708, 0]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.128159818907237, -0.7610216868708708, 0.3]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.128159818907237, -0.7610216868708708, 0.6000000000000001]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.128159818907237, -0.7610216868708708, 0.9000000000000001]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.8437094415959427, -1.172224778843028, 0.12]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.412610196218532, -0.349818594898714, 0.12]
          orientation: [0, 0, -0.2979881004802761, 0.9545695846674337]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]