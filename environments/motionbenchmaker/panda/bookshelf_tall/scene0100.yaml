fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8509898082622592, -0.7581485355791289, 0.6799999999999999]
          orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [0.7051064433301516, -0.6156548147879766, 0.6799999999999999]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [0.5807681085520147, -0.4400650301584865, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [1.146429107386066, -0.3043140394434444, 0.08000000000000007]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7070871379838407, -0.612612201422654, 0.08000000000000007]
          orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [0.5428155626472237, -0.4983652447841286, 0.08000000000000007]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [0.6986868172562285, -0.9921064125040064, 0.3800000000000001]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9622755045818867, -0.2206085508650485, 0.3800000000000001]
          orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354242]
          position: [0.3836628289896344, -0.7428452476216679, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
          position: [1.020724142194762, -0.6807088659897265, 0]
    - primitive_poses:
        - position: [1.020724142194762, -0.6807088659897265, 0.3]
          orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
          position: [1.020724142194762, -0.6807088659897265, 0.6000000000000001]
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
          position: [1.020724142194762, -0.6807088659897265, 0.9000000000000001]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
          position: [0.7479399731708942, -1.099742035476293, 0.12]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.2845467106002689, 0.9586621769354243]
          position: [1.29350831121863, -0.2616756965031597, 0.12]
      id: side_right
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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