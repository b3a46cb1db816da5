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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
          position: [1.252170921667406, -0.2428699974331574, 0.6799999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
          position: [1.025619877681809, -0.4443818636305091, 0.6799999999999999]
      id: Can2
    - primitive_poses:
        - position: [0.8334035117817608, -0.3693151953084397, 0.6799999999999999]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [1.21165841593138, -0.5692132192411929, 0.08000000000000007]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
    - primitive_poses:
        - position: [1.018036838396431, -0.5054660505137353, 0.08000000000000007]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8246400908600626, -0.4399077929690626, 0.08000000000000007]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.300954481373834, 0.1500996240855527, 0.3800000000000001]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
    - primitive_poses:
        - position: [1.053845711539532, -0.2170123294089671, 0.3800000000000001]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8122864882055403, -0.5394206327198789, 0.3800000000000001]
          orientation: [0, 0, -0.06171521372023995, 0.9980937993973638]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.356351102052682, -0.2153804059175899, 0]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
    - primitive_poses:
        - position: [1.356351102052682, -0.2153804059175899, 0.3]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.356351102052682, -0.2153804059175899, 0.6000000000000001]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.356351102052682, -0.2153804059175899, 0.9000000000000001]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.294753529910028, -0.711571638313055, 0.12]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.417948674195337, 0.2808108264778751, 0.12]
          orientation: [0, 0, -0.06171521372023996, 0.9980937993973639]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]