format: avlogs-manifest/1
name: demo
seed: 0
root: flights
classes: [pen, box, circle, rectangle, mug]
flights:
- id: demo-pen-00-free0
  path: free/demo-pen-00-free0.mcap
  object: pen
  instance: pen-00
  kind: free-flight
  split: train
  seed: 2610853492
  params:
    instance_index: 0
    instance_seed: 2968811710
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 48cf86adbbec140cc31521352950da967f0f9803d1c9b1086d817ca283196532
- id: demo-pen-00-free1
  path: free/demo-pen-00-free1.mcap
  object: pen
  instance: pen-00
  kind: free-flight
  split: train
  seed: 2963646880
  params:
    instance_index: 0
    instance_seed: 2968811710
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 6bf68916ffbc61becf259d482e92fc53df16e94d9f7a23541e7b2b8221ba4aa3
- id: demo-pen-01-free0
  path: free/demo-pen-01-free0.mcap
  object: pen
  instance: pen-01
  kind: free-flight
  split: train
  seed: 3849572249
  params:
    instance_index: 1
    instance_seed: 3831201730
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5554cae8648a49d77f01a4f5d2bfdff20cd8a86623241889af2d2e0830915b9c
- id: demo-pen-01-free1
  path: free/demo-pen-01-free1.mcap
  object: pen
  instance: pen-01
  kind: free-flight
  split: train
  seed: 1834199688
  params:
    instance_index: 1
    instance_seed: 3831201730
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 800c0bd02ef805d77170d40fd6cbc09d368ff61ba84755fa470129a2e42113da
- id: demo-pen-02-free0
  path: free/demo-pen-02-free0.mcap
  object: pen
  instance: pen-02
  kind: free-flight
  split: train
  seed: 145546562
  params:
    instance_index: 2
    instance_seed: 2926792190
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: f8a320373d1273b44a81b6712346ffce85f6ce0a9140e39314b119a5da78e149
- id: demo-pen-02-free1
  path: free/demo-pen-02-free1.mcap
  object: pen
  instance: pen-02
  kind: free-flight
  split: train
  seed: 1014801035
  params:
    instance_index: 2
    instance_seed: 2926792190
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5bed8a1c0e08c5bc4bc0d4b0234173424e86f42739e2c15a93133b97ecd05b5b
- id: demo-pen-03-free0
  path: free/demo-pen-03-free0.mcap
  object: pen
  instance: pen-03
  kind: free-flight
  split: train
  seed: 3056973862
  params:
    instance_index: 3
    instance_seed: 198478470
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 9c5198eff85d482c1fb245908d1017357416137d6b20d9c6f6f9b8324fd93410
- id: demo-pen-03-free1
  path: free/demo-pen-03-free1.mcap
  object: pen
  instance: pen-03
  kind: free-flight
  split: train
  seed: 3863644730
  params:
    instance_index: 3
    instance_seed: 198478470
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 8948e22e2e543860019aa25ff3408f61bf3f669af5d6015ff5d30be25f981675
- id: demo-pen-04-free0
  path: free/demo-pen-04-free0.mcap
  object: pen
  instance: pen-04
  kind: free-flight
  split: train
  seed: 324341247
  params:
    instance_index: 4
    instance_seed: 53917133
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 6cbd0e4d155d599db1cf7021cbd93d9066a9b5c6d4fae8786e4b1cd73e85dd40
- id: demo-pen-04-free1
  path: free/demo-pen-04-free1.mcap
  object: pen
  instance: pen-04
  kind: free-flight
  split: train
  seed: 1855829670
  params:
    instance_index: 4
    instance_seed: 53917133
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 0906b2c7852aacdcb99d6ac393108b9e6a79731856fda5a05e3ddcac955b2eff
- id: demo-pen-05-free0
  path: free/demo-pen-05-free0.mcap
  object: pen
  instance: pen-05
  kind: free-flight
  split: val
  seed: 998877570
  params:
    instance_index: 5
    instance_seed: 1387925762
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 95e0127b3a3666bb419914e6502bb0aaf7b79c6813a6076f4b1dabbc382436f3
- id: demo-pen-05-free1
  path: free/demo-pen-05-free1.mcap
  object: pen
  instance: pen-05
  kind: free-flight
  split: val
  seed: 4113044204
  params:
    instance_index: 5
    instance_seed: 1387925762
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: d90a07961c2f9734e03a21fb15812ff6c03726407f78ac9b686c261a3aca0b54
- id: demo-pen-06-free0
  path: free/demo-pen-06-free0.mcap
  object: pen
  instance: pen-06
  kind: free-flight
  split: test
  seed: 4085968735
  params:
    instance_index: 6
    instance_seed: 3226724236
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 0cd145c42e5f200ed80e503b9ee3bb1ab17be253bcb34cdabf08dce463c5754e
- id: demo-pen-06-free1
  path: free/demo-pen-06-free1.mcap
  object: pen
  instance: pen-06
  kind: free-flight
  split: test
  seed: 3155709108
  params:
    instance_index: 6
    instance_seed: 3226724236
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 0505f915d6206014c31c8ed4feec12502842aa0e4003b4c5dcf45bebac23a29e
- id: demo-pen-07-free0
  path: free/demo-pen-07-free0.mcap
  object: pen
  instance: pen-07
  kind: free-flight
  split: test
  seed: 1536972141
  params:
    instance_index: 7
    instance_seed: 3185474749
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: cddab03fa6b307bb51c044f7dd282bfa46785e7a3732468b79c47ca2cc7f0662
- id: demo-pen-07-free1
  path: free/demo-pen-07-free1.mcap
  object: pen
  instance: pen-07
  kind: free-flight
  split: test
  seed: 560448880
  params:
    instance_index: 7
    instance_seed: 3185474749
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 3b0a0db7b556afeb5f38584668b438c867e09bafc0ab3c77f1f94912691a8e7c
- id: demo-pen-08-free0
  path: free/demo-pen-08-free0.mcap
  object: pen
  instance: pen-08
  kind: free-flight
  split: test
  seed: 1782524567
  params:
    instance_index: 8
    instance_seed: 2012181747
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: b397612ab98457ab044cce01d3abbb9c46ee79c163523f3144f37d764f7d8575
- id: demo-pen-08-free1
  path: free/demo-pen-08-free1.mcap
  object: pen
  instance: pen-08
  kind: free-flight
  split: test
  seed: 1345191478
  params:
    instance_index: 8
    instance_seed: 2012181747
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 4faf94152cb931ad10cb3b1940a9633ed0b56f3ada4e8f2f12bbdb4892e5b198
- id: demo-box-00-free0
  path: free/demo-box-00-free0.mcap
  object: box
  instance: box-00
  kind: free-flight
  split: train
  seed: 2361480966
  params:
    instance_index: 0
    instance_seed: 3964924996
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: e6477f2f0280c4009d84fc1b412e44a51bb2024e6d1274c233be3b6a1e22a044
- id: demo-box-00-free1
  path: free/demo-box-00-free1.mcap
  object: box
  instance: box-00
  kind: free-flight
  split: train
  seed: 3296782725
  params:
    instance_index: 0
    instance_seed: 3964924996
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 84504f8d18f3f5b68f3e6229cbba837389a9ca4ba02db7f76a886993245e8a18
- id: demo-box-01-free0
  path: free/demo-box-01-free0.mcap
  object: box
  instance: box-01
  kind: free-flight
  split: train
  seed: 2372972340
  params:
    instance_index: 1
    instance_seed: 901243215
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 24260590d60084816a52317958a99bdb4bcdfce1139c09979a5428a50f3cb3f4
- id: demo-box-01-free1
  path: free/demo-box-01-free1.mcap
  object: box
  instance: box-01
  kind: free-flight
  split: train
  seed: 1813166511
  params:
    instance_index: 1
    instance_seed: 901243215
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 4f95ebbabcfd7adef097c79b5c0ddde2bc9d8d8e2c6998ee48cd7ebbc4ad606f
- id: demo-box-02-free0
  path: free/demo-box-02-free0.mcap
  object: box
  instance: box-02
  kind: free-flight
  split: train
  seed: 2868988164
  params:
    instance_index: 2
    instance_seed: 3884055042
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 752538857e19ddd01748077fea6c973b0d570ebcc09fe792192e8841a533d4fb
- id: demo-box-02-free1
  path: free/demo-box-02-free1.mcap
  object: box
  instance: box-02
  kind: free-flight
  split: train
  seed: 3599916686
  params:
    instance_index: 2
    instance_seed: 3884055042
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: b03be00461dc8ec8999a49e13673908ccda6c7f262a1fb6b5e5237dab0180810
- id: demo-box-03-free0
  path: free/demo-box-03-free0.mcap
  object: box
  instance: box-03
  kind: free-flight
  split: train
  seed: 1226300666
  params:
    instance_index: 3
    instance_seed: 1680122868
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 1f2bcc5ab36dac2eb94ac5d07ca04dc0e5eb6ef3dd46345aa1e85f098145e384
- id: demo-box-03-free1
  path: free/demo-box-03-free1.mcap
  object: box
  instance: box-03
  kind: free-flight
  split: train
  seed: 1289612921
  params:
    instance_index: 3
    instance_seed: 1680122868
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5b76b262405f28c1b2c80abe31a859f90d6a372c4845b4a96feee872c0291303
- id: demo-box-04-free0
  path: free/demo-box-04-free0.mcap
  object: box
  instance: box-04
  kind: free-flight
  split: train
  seed: 2140201189
  params:
    instance_index: 4
    instance_seed: 1735430462
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: c8f01457f0e655389cc3ae8ebca5f9f7e59ebe268c38dec537bf38ce37512919
- id: demo-box-04-free1
  path: free/demo-box-04-free1.mcap
  object: box
  instance: box-04
  kind: free-flight
  split: train
  seed: 2659673963
  params:
    instance_index: 4
    instance_seed: 1735430462
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: b6dddbb63d4f978845ec9f32df6ffaa4d9e6f7b76a2d279b205b10400ae4add1
- id: demo-box-05-free0
  path: free/demo-box-05-free0.mcap
  object: box
  instance: box-05
  kind: free-flight
  split: val
  seed: 3461287106
  params:
    instance_index: 5
    instance_seed: 3507651262
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 266458cd5fbf6f367168be08a1bda76d12206ffefe7f2f0eeacd1b91911480b4
- id: demo-box-05-free1
  path: free/demo-box-05-free1.mcap
  object: box
  instance: box-05
  kind: free-flight
  split: val
  seed: 1633758531
  params:
    instance_index: 5
    instance_seed: 3507651262
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: a8dcb9966a74b28d66f9e8190224ac6d6563b5675a0ba8c70b30c1d471457872
- id: demo-box-06-free0
  path: free/demo-box-06-free0.mcap
  object: box
  instance: box-06
  kind: free-flight
  split: test
  seed: 3715863587
  params:
    instance_index: 6
    instance_seed: 2628780106
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5c720aa5475c31a05e0332f22dbad18f8b2814a1e7b5c0a9c5a3b1e92b1e5f69
- id: demo-box-06-free1
  path: free/demo-box-06-free1.mcap
  object: box
  instance: box-06
  kind: free-flight
  split: test
  seed: 3418653666
  params:
    instance_index: 6
    instance_seed: 2628780106
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 05261db0261c6ea03c7b594ee336568c7f129e4f94e7c8060d9b90da13f8d8ef
- id: demo-box-07-free0
  path: free/demo-box-07-free0.mcap
  object: box
  instance: box-07
  kind: free-flight
  split: test
  seed: 3231487652
  params:
    instance_index: 7
    instance_seed: 253989330
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: a60b720f43533fd23539a3143b970027c18814d8e1a07b57369b46a2cef39e02
- id: demo-box-07-free1
  path: free/demo-box-07-free1.mcap
  object: box
  instance: box-07
  kind: free-flight
  split: test
  seed: 488236304
  params:
    instance_index: 7
    instance_seed: 253989330
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 573e056d15a1882db7c6acb93c171119700a10f11aaa33e341fbed86e7a8b4dd
- id: demo-box-08-free0
  path: free/demo-box-08-free0.mcap
  object: box
  instance: box-08
  kind: free-flight
  split: test
  seed: 2575986351
  params:
    instance_index: 8
    instance_seed: 1236819798
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: cbd6f013d1570b701f0c2f20f5d66b2907fef16d9b9854e4b40d913c86ea6122
- id: demo-box-08-free1
  path: free/demo-box-08-free1.mcap
  object: box
  instance: box-08
  kind: free-flight
  split: test
  seed: 3797143837
  params:
    instance_index: 8
    instance_seed: 1236819798
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: a45704bb26d08490d7907b7f4cd0e15bc50b074c4d39fb7ad833ddfc77b8fd84
- id: demo-circle-00-free0
  path: free/demo-circle-00-free0.mcap
  object: circle
  instance: circle-00
  kind: free-flight
  split: train
  seed: 2108817097
  params:
    instance_index: 0
    instance_seed: 3141116543
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 589227d85bc410927a4bf65ef699e3716e0ffb03d116c6dac58767a99252e6f7
- id: demo-circle-00-free1
  path: free/demo-circle-00-free1.mcap
  object: circle
  instance: circle-00
  kind: free-flight
  split: train
  seed: 2860320803
  params:
    instance_index: 0
    instance_seed: 3141116543
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 729a936265c62701183514738728a4a491f3724c7212fb889fe8f7c434469538
- id: demo-circle-01-free0
  path: free/demo-circle-01-free0.mcap
  object: circle
  instance: circle-01
  kind: free-flight
  split: train
  seed: 1032998148
  params:
    instance_index: 1
    instance_seed: 1961547765
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: f124a8371df2a8efc0c4d43453591bb089243f0655c23d4728f92f4c2fec3927
- id: demo-circle-01-free1
  path: free/demo-circle-01-free1.mcap
  object: circle
  instance: circle-01
  kind: free-flight
  split: train
  seed: 309035019
  params:
    instance_index: 1
    instance_seed: 1961547765
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 793477b28b877262e9907382085bd082b403db2040ff892fc36ee3dd8c753ad7
- id: demo-circle-02-free0
  path: free/demo-circle-02-free0.mcap
  object: circle
  instance: circle-02
  kind: free-flight
  split: train
  seed: 3553857461
  params:
    instance_index: 2
    instance_seed: 1425400168
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: d85a8febf0743f1913ec4cff58634f629f1fe08b55543f70e5324351abf8d93e
- id: demo-circle-02-free1
  path: free/demo-circle-02-free1.mcap
  object: circle
  instance: circle-02
  kind: free-flight
  split: train
  seed: 630708839
  params:
    instance_index: 2
    instance_seed: 1425400168
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 9057ebe113e8b8e76bde61a5a2c37b7e3a9bd424c743713b274b0fbdfc49fc2c
- id: demo-circle-03-free0
  path: free/demo-circle-03-free0.mcap
  object: circle
  instance: circle-03
  kind: free-flight
  split: train
  seed: 401998136
  params:
    instance_index: 3
    instance_seed: 3842683572
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: d5b1480dbb55614042f3593cbf64dd52d9eb38ce468b48a1213e550f751e397c
- id: demo-circle-03-free1
  path: free/demo-circle-03-free1.mcap
  object: circle
  instance: circle-03
  kind: free-flight
  split: train
  seed: 1427543905
  params:
    instance_index: 3
    instance_seed: 3842683572
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5bd5ca890e098316c304a140c580014d4c4bf4fc59376170dea05addd8f9a075
- id: demo-circle-04-free0
  path: free/demo-circle-04-free0.mcap
  object: circle
  instance: circle-04
  kind: free-flight
  split: train
  seed: 601622750
  params:
    instance_index: 4
    instance_seed: 1670527063
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 97fb75e34a0fcf517b3ea6199693bcb37a7a714eecb2944ee9f3b9456ba7d4be
- id: demo-circle-04-free1
  path: free/demo-circle-04-free1.mcap
  object: circle
  instance: circle-04
  kind: free-flight
  split: train
  seed: 935472883
  params:
    instance_index: 4
    instance_seed: 1670527063
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 805bcb666762cf71c878e8280da2a16a095363d4aa37a14f45496eb3e82ee2fb
- id: demo-circle-05-free0
  path: free/demo-circle-05-free0.mcap
  object: circle
  instance: circle-05
  kind: free-flight
  split: val
  seed: 2649906692
  params:
    instance_index: 5
    instance_seed: 3608231367
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 7933abc66262f02617e1895fcba48a3cc424043526bc691050cb1bf202fef61e
- id: demo-circle-05-free1
  path: free/demo-circle-05-free1.mcap
  object: circle
  instance: circle-05
  kind: free-flight
  split: val
  seed: 3653490071
  params:
    instance_index: 5
    instance_seed: 3608231367
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 6f4a0dc3c001c1547bf5c9e8bbec44ff377cb3d22b119b53b897dec3e096c977
- id: demo-circle-06-free0
  path: free/demo-circle-06-free0.mcap
  object: circle
  instance: circle-06
  kind: free-flight
  split: test
  seed: 3646018527
  params:
    instance_index: 6
    instance_seed: 3276648838
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 928be21ffed93c2c4b6c4a20a7345c1b7b697cc325a2f952af7361c19dde6e67
- id: demo-circle-06-free1
  path: free/demo-circle-06-free1.mcap
  object: circle
  instance: circle-06
  kind: free-flight
  split: test
  seed: 1736789741
  params:
    instance_index: 6
    instance_seed: 3276648838
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 2b78e5c146c2b3f869798ab803208fdbbcd33ffa08c5e8f384e61c34e194100a
- id: demo-circle-07-free0
  path: free/demo-circle-07-free0.mcap
  object: circle
  instance: circle-07
  kind: free-flight
  split: test
  seed: 4071315136
  params:
    instance_index: 7
    instance_seed: 184805226
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5808bd753132545964e176d3467bd75664584a5a5c84e8017b348166c46a279f
- id: demo-circle-07-free1
  path: free/demo-circle-07-free1.mcap
  object: circle
  instance: circle-07
  kind: free-flight
  split: test
  seed: 610367365
  params:
    instance_index: 7
    instance_seed: 184805226
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: e3904b027dc6c1c330c9d7eb2e402ed4629be8fddcf1a70df03cc21b647d1cef
- id: demo-circle-08-free0
  path: free/demo-circle-08-free0.mcap
  object: circle
  instance: circle-08
  kind: free-flight
  split: test
  seed: 3780969134
  params:
    instance_index: 8
    instance_seed: 2022842883
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 23a7fdd55de5908c3e4cc6a9c358d4b70878e90aa2814c63f1f2c323e24e5877
- id: demo-circle-08-free1
  path: free/demo-circle-08-free1.mcap
  object: circle
  instance: circle-08
  kind: free-flight
  split: test
  seed: 2890400965
  params:
    instance_index: 8
    instance_seed: 2022842883
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: c968a8fd99e4de288ec3d0732339f6bf127e0c334abd2a14212f7574acdd4726
- id: demo-rectangle-00-free0
  path: free/demo-rectangle-00-free0.mcap
  object: rectangle
  instance: rectangle-00
  kind: free-flight
  split: train
  seed: 1703403571
  params:
    instance_index: 0
    instance_seed: 2613022947
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 35943bcaa867df6861953311636eee552591c0074377ecb1676c25160ace9406
- id: demo-rectangle-00-free1
  path: free/demo-rectangle-00-free1.mcap
  object: rectangle
  instance: rectangle-00
  kind: free-flight
  split: train
  seed: 1696165796
  params:
    instance_index: 0
    instance_seed: 2613022947
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5dab5ca3d2a8139227dc96a8b1124f9f8196b8bda29c60c217d74a5f6e69e7ac
- id: demo-rectangle-01-free0
  path: free/demo-rectangle-01-free0.mcap
  object: rectangle
  instance: rectangle-01
  kind: free-flight
  split: train
  seed: 2878171766
  params:
    instance_index: 1
    instance_seed: 3679268941
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 390c083fa55c61d46ddd597b6961895b62f6f0e792ae6369d077825da6c5c34c
- id: demo-rectangle-01-free1
  path: free/demo-rectangle-01-free1.mcap
  object: rectangle
  instance: rectangle-01
  kind: free-flight
  split: train
  seed: 2342903023
  params:
    instance_index: 1
    instance_seed: 3679268941
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: f671efe5cedfe4dfa813354c49ffcc69ddd6f113c878c0597b2bd6ea6e7d6b77
- id: demo-rectangle-02-free0
  path: free/demo-rectangle-02-free0.mcap
  object: rectangle
  instance: rectangle-02
  kind: free-flight
  split: train
  seed: 2727791854
  params:
    instance_index: 2
    instance_seed: 3170341645
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 496381bd9dca79ffbcc2ac3d320ca4d2f84a4f93c1c763ec56bbb169e551d469
- id: demo-rectangle-02-free1
  path: free/demo-rectangle-02-free1.mcap
  object: rectangle
  instance: rectangle-02
  kind: free-flight
  split: train
  seed: 1112241321
  params:
    instance_index: 2
    instance_seed: 3170341645
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: ceb0e19c18490a29bc1903b6aaeac6c4da81cf84880d003e39882f30b9d75557
- id: demo-rectangle-03-free0
  path: free/demo-rectangle-03-free0.mcap
  object: rectangle
  instance: rectangle-03
  kind: free-flight
  split: train
  seed: 1019891363
  params:
    instance_index: 3
    instance_seed: 2997468713
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 6cdb67047e06bffe2a4e90b3d3c5b5a4fe18c3cc7fe07a91c2fdb03122cf7a9e
- id: demo-rectangle-03-free1
  path: free/demo-rectangle-03-free1.mcap
  object: rectangle
  instance: rectangle-03
  kind: free-flight
  split: train
  seed: 3362554278
  params:
    instance_index: 3
    instance_seed: 2997468713
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 8762eb1d839c6d900d62e100cbf4586d96c24577892ff729cf8d116e78ea9bb4
- id: demo-rectangle-04-free0
  path: free/demo-rectangle-04-free0.mcap
  object: rectangle
  instance: rectangle-04
  kind: free-flight
  split: train
  seed: 2352137173
  params:
    instance_index: 4
    instance_seed: 2298030710
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: c8da035fca941cf66b7e74bd2f16321fc2edd10681eb3bba8110cd1d1b247f23
- id: demo-rectangle-04-free1
  path: free/demo-rectangle-04-free1.mcap
  object: rectangle
  instance: rectangle-04
  kind: free-flight
  split: train
  seed: 1803735978
  params:
    instance_index: 4
    instance_seed: 2298030710
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: fd9ef70a5f37f2f6b07a3fd9b24b560094d5c4e699ce8d28d1772ca165a36875
- id: demo-rectangle-05-free0
  path: free/demo-rectangle-05-free0.mcap
  object: rectangle
  instance: rectangle-05
  kind: free-flight
  split: val
  seed: 3308103480
  params:
    instance_index: 5
    instance_seed: 2975998657
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: ccf94c0bfd36c3a0b58346f4d2bebe644627f3ec7ecb6678650d6f171ed9b23c
- id: demo-rectangle-05-free1
  path: free/demo-rectangle-05-free1.mcap
  object: rectangle
  instance: rectangle-05
  kind: free-flight
  split: val
  seed: 995968689
  params:
    instance_index: 5
    instance_seed: 2975998657
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 0d00a3bfb073ddf62cfa2e5dcc2505fe61fcb4ce5911f126533b769fb1244417
- id: demo-rectangle-06-free0
  path: free/demo-rectangle-06-free0.mcap
  object: rectangle
  instance: rectangle-06
  kind: free-flight
  split: test
  seed: 2567764264
  params:
    instance_index: 6
    instance_seed: 1912161888
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 0dce3ea1348571a10f9758675e81b86cd2c4772c29d33ca88d13cbc2b1348521
- id: demo-rectangle-06-free1
  path: free/demo-rectangle-06-free1.mcap
  object: rectangle
  instance: rectangle-06
  kind: free-flight
  split: test
  seed: 3408303724
  params:
    instance_index: 6
    instance_seed: 1912161888
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: f7ecb3eaea7c7402d3619be865c8fac78bcb6e92c97b5c05628df70ccafa6073
- id: demo-rectangle-07-free0
  path: free/demo-rectangle-07-free0.mcap
  object: rectangle
  instance: rectangle-07
  kind: free-flight
  split: test
  seed: 939840058
  params:
    instance_index: 7
    instance_seed: 2829527381
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 951c0da41323f658de4c8c2775775e71cb4897e48443bf82bc4a8a8f63cac7b3
- id: demo-rectangle-07-free1
  path: free/demo-rectangle-07-free1.mcap
  object: rectangle
  instance: rectangle-07
  kind: free-flight
  split: test
  seed: 3586081752
  params:
    instance_index: 7
    instance_seed: 2829527381
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: b5f6f52b219f0b2ef77ad1296d3935b00fc877856934f0cb7ca05cefdbef633d
- id: demo-rectangle-08-free0
  path: free/demo-rectangle-08-free0.mcap
  object: rectangle
  instance: rectangle-08
  kind: free-flight
  split: test
  seed: 674830169
  params:
    instance_index: 8
    instance_seed: 1513406984
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: a0aeb4f1adac122dab86174fe427afe232fa48157bc7408c3e5006e793aa0bcc
- id: demo-rectangle-08-free1
  path: free/demo-rectangle-08-free1.mcap
  object: rectangle
  instance: rectangle-08
  kind: free-flight
  split: test
  seed: 2402228366
  params:
    instance_index: 8
    instance_seed: 1513406984
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 24211bd5d46f3a72a57c1341b9557d3a6bfc89ddbd35e1c8c740e5f3e5ad9d13
- id: demo-mug-00-free0
  path: free/demo-mug-00-free0.mcap
  object: mug
  instance: mug-00
  kind: free-flight
  split: train
  seed: 793340062
  params:
    instance_index: 0
    instance_seed: 1874364848
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: fc5b41bd9d7f2d8473242c09b7aca3175ca1db8cdf9ba7d1efa466a00e1cde45
- id: demo-mug-00-free1
  path: free/demo-mug-00-free1.mcap
  object: mug
  instance: mug-00
  kind: free-flight
  split: train
  seed: 3609711442
  params:
    instance_index: 0
    instance_seed: 1874364848
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: ca79a641a09307eacf0e2c9723015c2fa7e8697aa06e19cef69363498f0a591c
- id: demo-mug-01-free0
  path: free/demo-mug-01-free0.mcap
  object: mug
  instance: mug-01
  kind: free-flight
  split: train
  seed: 123164341
  params:
    instance_index: 1
    instance_seed: 2040376534
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: dd0f73909980b399f23f5e9743801bf16256626fafdcabd646892634b92700fe
- id: demo-mug-01-free1
  path: free/demo-mug-01-free1.mcap
  object: mug
  instance: mug-01
  kind: free-flight
  split: train
  seed: 3021595194
  params:
    instance_index: 1
    instance_seed: 2040376534
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 1788a02def2e9e6183da28aedae1354f8364674e3dd75f6f0bb1d348ea66ef3e
- id: demo-mug-02-free0
  path: free/demo-mug-02-free0.mcap
  object: mug
  instance: mug-02
  kind: free-flight
  split: train
  seed: 2699223131
  params:
    instance_index: 2
    instance_seed: 366692492
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 81b678ab8ec1bba405de6683a65e867170da6cb3153957e3bfef85f54ef38a00
- id: demo-mug-02-free1
  path: free/demo-mug-02-free1.mcap
  object: mug
  instance: mug-02
  kind: free-flight
  split: train
  seed: 1047198340
  params:
    instance_index: 2
    instance_seed: 366692492
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: dfb405ee6baad7ce696bb319b8331764508f3e2c2236fda309adba048a055fb5
- id: demo-mug-03-free0
  path: free/demo-mug-03-free0.mcap
  object: mug
  instance: mug-03
  kind: free-flight
  split: train
  seed: 2676526782
  params:
    instance_index: 3
    instance_seed: 3971982538
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: cbaa3bf123a4bc9968d4a49f971a06a120ea27bcc4f904ff29c763086266f2b2
- id: demo-mug-03-free1
  path: free/demo-mug-03-free1.mcap
  object: mug
  instance: mug-03
  kind: free-flight
  split: train
  seed: 2369700915
  params:
    instance_index: 3
    instance_seed: 3971982538
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 141bec432483dcd2004279c7cf005b008f824c78a3119c707213a426380ff0ce
- id: demo-mug-04-free0
  path: free/demo-mug-04-free0.mcap
  object: mug
  instance: mug-04
  kind: free-flight
  split: train
  seed: 2393829814
  params:
    instance_index: 4
    instance_seed: 990236870
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: e8e0e23854da1ade8e463a817fa00db3b56708269c00533b97b317c8caa5fba5
- id: demo-mug-04-free1
  path: free/demo-mug-04-free1.mcap
  object: mug
  instance: mug-04
  kind: free-flight
  split: train
  seed: 3448241340
  params:
    instance_index: 4
    instance_seed: 990236870
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 8afc40931e59451d2927b0bead581a17303f5f96e2ef2c940d70ff07ee0f0c5e
- id: demo-mug-05-free0
  path: free/demo-mug-05-free0.mcap
  object: mug
  instance: mug-05
  kind: free-flight
  split: val
  seed: 1377073089
  params:
    instance_index: 5
    instance_seed: 1462329772
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 367875c5b42eacf0c413caadc6d57a12bd65d2da78cf844bcf432b3e2c8203a7
- id: demo-mug-05-free1
  path: free/demo-mug-05-free1.mcap
  object: mug
  instance: mug-05
  kind: free-flight
  split: val
  seed: 1028699043
  params:
    instance_index: 5
    instance_seed: 1462329772
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 4e6c6295dd6bc4bb688a55c1225e4069a05fa7c09f5ebc714affa52bc33486b1
- id: demo-mug-06-free0
  path: free/demo-mug-06-free0.mcap
  object: mug
  instance: mug-06
  kind: free-flight
  split: test
  seed: 4104377161
  params:
    instance_index: 6
    instance_seed: 1183529152
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 2226920aecb2fd6e6434a0adec3a7fda107e5987e9373bbc3c48f244ed55fc7d
- id: demo-mug-06-free1
  path: free/demo-mug-06-free1.mcap
  object: mug
  instance: mug-06
  kind: free-flight
  split: test
  seed: 1934067027
  params:
    instance_index: 6
    instance_seed: 1183529152
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: eebd75b53fdd62030e96145e0addbc22aa254f04d283e2615c0a19db081d3cd6
- id: demo-mug-07-free0
  path: free/demo-mug-07-free0.mcap
  object: mug
  instance: mug-07
  kind: free-flight
  split: test
  seed: 1828337231
  params:
    instance_index: 7
    instance_seed: 3025282531
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: a4798e4115935be91287fd45ab3788a844114e4b4ef3e4dbc384c311c1019590
- id: demo-mug-07-free1
  path: free/demo-mug-07-free1.mcap
  object: mug
  instance: mug-07
  kind: free-flight
  split: test
  seed: 3933396193
  params:
    instance_index: 7
    instance_seed: 3025282531
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 5f6934116a17a186782702eaa273e6494e3604d72598202bfbd9faa67862d931
- id: demo-mug-08-free0
  path: free/demo-mug-08-free0.mcap
  object: mug
  instance: mug-08
  kind: free-flight
  split: test
  seed: 1242284661
  params:
    instance_index: 8
    instance_seed: 2780732122
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: 50d8323723781d6da9ee37d9c75502b9f844f8a70ad17eed0b51cc1be7045893
- id: demo-mug-08-free1
  path: free/demo-mug-08-free1.mcap
  object: mug
  instance: mug-08
  kind: free-flight
  split: test
  seed: 3180990927
  params:
    instance_index: 8
    instance_seed: 2780732122
    free:
      frames: 30
      frame_period_ns: 200000000
      hover_frames: 4
      target_size_px: [170.0, 290.0]
      offset_sigma_px: [120.0, 70.0]
      offset_max_px: [380.0, 220.0]
      drift_px: 3.0
      azimuth_jitter_rad: 0.3
      roll_jitter_rad: 0.03
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: false
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 30
  sha256: ada73af8e040352801b0452aefd0ced7fc345c3f02b684f38ca3c28f89f58201
- id: demo-pen-06-grid0
  path: grid/demo-pen-06-grid0.mcap
  object: pen
  instance: pen-06
  kind: grid-scan
  split: test
  seed: 116612262
  params:
    instance_index: 6
    instance_seed: 3226724236
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: c285167f89ad9bfae1eb1cfc09a7ac7c57d16fc4e9b95d816ad0c28feb7f0368
- id: demo-pen-07-grid0
  path: grid/demo-pen-07-grid0.mcap
  object: pen
  instance: pen-07
  kind: grid-scan
  split: test
  seed: 3434014874
  params:
    instance_index: 7
    instance_seed: 3185474749
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 8a77c0382d667916810bdb9978bcae91eee563acf63e1b879cc4384e7f33648d
- id: demo-pen-08-grid0
  path: grid/demo-pen-08-grid0.mcap
  object: pen
  instance: pen-08
  kind: grid-scan
  split: test
  seed: 4194601829
  params:
    instance_index: 8
    instance_seed: 2012181747
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 535fed0c99082de34b6803992ceaac10d2001b141186b668859edc746c05b02a
- id: demo-box-06-grid0
  path: grid/demo-box-06-grid0.mcap
  object: box
  instance: box-06
  kind: grid-scan
  split: test
  seed: 1557856660
  params:
    instance_index: 6
    instance_seed: 2628780106
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: bd8c6718da5c19a11138a3b20c525258feea1c9d26f1e7c3bab815a8065ab697
- id: demo-box-07-grid0
  path: grid/demo-box-07-grid0.mcap
  object: box
  instance: box-07
  kind: grid-scan
  split: test
  seed: 4114989869
  params:
    instance_index: 7
    instance_seed: 253989330
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 176d36b1139c95cae3fcec6e13faceea169519b24b36b4d19d93ed5f0a503c3a
- id: demo-box-08-grid0
  path: grid/demo-box-08-grid0.mcap
  object: box
  instance: box-08
  kind: grid-scan
  split: test
  seed: 96414450
  params:
    instance_index: 8
    instance_seed: 1236819798
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: ed59af4a161ea5584dedfaed880989062bbee6c7d585525d090b7e829f45e6f6
- id: demo-circle-06-grid0
  path: grid/demo-circle-06-grid0.mcap
  object: circle
  instance: circle-06
  kind: grid-scan
  split: test
  seed: 1867962111
  params:
    instance_index: 6
    instance_seed: 3276648838
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: ac5487e0be6a033ad3b0ef0a16fee82ed6ce67c9caf26239e29ee758266d8ba7
- id: demo-circle-07-grid0
  path: grid/demo-circle-07-grid0.mcap
  object: circle
  instance: circle-07
  kind: grid-scan
  split: test
  seed: 3281640767
  params:
    instance_index: 7
    instance_seed: 184805226
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 4b6cd09775edc9ba963936d87a28e3a0575e22dff33a6f4ab59c9234de7e61f0
- id: demo-circle-08-grid0
  path: grid/demo-circle-08-grid0.mcap
  object: circle
  instance: circle-08
  kind: grid-scan
  split: test
  seed: 719001358
  params:
    instance_index: 8
    instance_seed: 2022842883
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 9a39a11a109d571669c4006c22d8786c1017c0c8f964f7e3a75a0e868843eaa1
- id: demo-rectangle-06-grid0
  path: grid/demo-rectangle-06-grid0.mcap
  object: rectangle
  instance: rectangle-06
  kind: grid-scan
  split: test
  seed: 1851933974
  params:
    instance_index: 6
    instance_seed: 1912161888
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 729e300f037b60b2632af760b5baf2a4ad28669a26ca11cbeba98d139394e29e
- id: demo-rectangle-07-grid0
  path: grid/demo-rectangle-07-grid0.mcap
  object: rectangle
  instance: rectangle-07
  kind: grid-scan
  split: test
  seed: 3238312706
  params:
    instance_index: 7
    instance_seed: 2829527381
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 4c050a334c3c2cde1f9a37788147d9520f62f0484031bf53cd28632ad072f76e
- id: demo-rectangle-08-grid0
  path: grid/demo-rectangle-08-grid0.mcap
  object: rectangle
  instance: rectangle-08
  kind: grid-scan
  split: test
  seed: 2097775541
  params:
    instance_index: 8
    instance_seed: 1513406984
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: b4871676c41b8bfae29dd72fb3c92cdc3de7614dd7dfd56666cb2ef6be0bccfd
- id: demo-mug-06-grid0
  path: grid/demo-mug-06-grid0.mcap
  object: mug
  instance: mug-06
  kind: grid-scan
  split: test
  seed: 1772097161
  params:
    instance_index: 6
    instance_seed: 1183529152
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 4da7713584bfecf6ca6d6912f200f1bc12064a4fb409973f77bd0eb70358dc67
- id: demo-mug-07-grid0
  path: grid/demo-mug-07-grid0.mcap
  object: mug
  instance: mug-07
  kind: grid-scan
  split: test
  seed: 1343103099
  params:
    instance_index: 7
    instance_seed: 3025282531
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: 8729cc64478fbfaef0301558c58f621cd85294d9d89c041dc02d0885bb94c93c
- id: demo-mug-08-grid0
  path: grid/demo-mug-08-grid0.mcap
  object: mug
  instance: mug-08
  kind: grid-scan
  split: test
  seed: 853184386
  params:
    instance_index: 8
    instance_seed: 2780732122
    grid:
      step_px: 10.0
      step_multiple: 4
      extent_px: [440.0, 260.0]
      target_size_px: 230.0
      frames_per_cell: 1
      jitter_px: 1.5
      cell_period_ns: 100000000
    capture:
      jpeg_quality: [80, 92]
      noise_sigma: [1.0, 4.0]
      distort: true
      masks: true
    scene:
      clutter_min: 3
      clutter_max: 8
      clutter_radius_m: [0.26, 0.75]
      view_azimuth_rad: [-3.141592653589793, 3.141592653589793]
      pitch_rad: [0.5235987755982988, 0.8726646259971648]
      light_diffuse: [0.45, 0.9]
      ambient: [0.15, 0.35]
      shadow_size_px: 1024
      multisamples: 0
  frames: 299
  sha256: a8460b818953e9e8909abde9c687c9bc05be64c6f6d8d3b454c7bf5a61d4f611
