robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
          position: [0.7149283502754298, -0.9435646036200194, 0.6799999999999999]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - position: [0.6981964636900722, -0.7264072928427232, 0.6799999999999999]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
          position: [0.080464796786897, -0.8252035411297146, 0.6799999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [0.214037492521989, -1.206889573766055, 0.08000000000000007]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7832221171716605, -0.6817081786183079, 0.08000000000000007]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.286972248575707, -0.7166398336164309, 0.08000000000000007]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3183331819585846, -1.152059945949669, 0.3800000000000001]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.628055375214684, -0.763281393742931, 0.3800000000000001]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7011920378149616, -0.4988789942101446, 0.3800000000000001]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5542930604706392, -1.140989449693067, 0]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5542930604706392, -1.140989449693067, 0.3]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5542930604706392, -1.140989449693067, 0.6000000000000001]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5542930604706392, -1.140989449693067, 0.9000000000000001]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
          position: [0.111724096558107, -1.373653826384875, 0.12]
    - id: side_right
      primitive_poses:
        - position: [0.9968620243831714, -0.9083250730012581, 0.12]
          orientation: [0, 0, -0.5170450882739257, 0.8559581629331006]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]