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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [1.071625724538178, -0.6561399127332528, 0.6799999999999999]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [1.090585364403786, -0.186723239887109, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [0.7522576772916143, -0.4033933541074545, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [0.9190874942421656, -0.949053924584302, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitive_poses:
        - position: [0.8221363903418011, -0.702216738252745, 0.08000000000000007]
          orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6540974492786403, -0.5918871247228441, 0.08000000000000007]
          orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8973882374867268, -0.9907222744667366, 0.3800000000000001]
          orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [1.065431773648546, -0.2350248306835852, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.2377600454577372, 0.9713239216574122]
          position: [0.5375799825417414, -0.8156316808671967, 0.3800000000000001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
          position: [1.175986659851574, -0.6722436916850052, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.175986659851574, -0.6722436916850052, 0.3]
          orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
      id: shelf_middle_bottom
    - primitive_poses:
        - position: [1.175986659851574, -0.6722436916850052, 0.6000000000000001]
          orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
          position: [1.175986659851574, -0.6722436916850052, 0.9000000000000001]
      id: shelf_top
    - primitive_poses:
        - position: [0.9450446400841204, -1.11571385246894, 0.12]
          orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2377600454577373, 0.9713239216574122]
          position: [1.406928679619028, -0.2287735309010706, 0.12]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]