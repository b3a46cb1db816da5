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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
          position: [0.8016440363047345, 0.4812375455463577, 0.3528741384182755]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3455073489544635, 0.9384160440968913]
          position: [0.6769299814944241, 0.8511072334421281, 0.4028741384182755]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2128376536249508, 0.9770875770366879]
          position: [1.242747854729302, 0.6071043357158579, 0.4028741384182755]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.08091024396980624, 0.9967213915737669]
          position: [1.128914681627093, 0.4800458800375437, 0.4528741384182755]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.409354453799811, 0.9123754332259602]
          position: [0.631056049965986, 0.6774918521329484, 0.4528741384182755]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1439313854126136, 0.9895876698368899]
          position: [0.6915163518312809, 0.2122762432187469, 0.4528741384182755]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.7892940281988953, 0.6140154208564812]
          position: [0.984944233408969, 0.8481933577932739, 0.4528741384182755]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
          position: [1.122510187629014, 1.527517570557381, -0.09712586158172457]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.2778546256892264, 1.216781377486504, -0.09712586158172457]
          orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.709456330096227, -0.06794293532888457, -0.09712586158172457]
          orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8648007681564387, -0.3786791283997616, -0.09712586158172457]
          orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - position: [0.9936554778927266, 0.5744192210788097, 0.2528741384182754]
          orientation: [0, 0, 0.1753479684326319, 0.984506521038103]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
robot_model_name: panda