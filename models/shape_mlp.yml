%YAML:1.0
---
format: hybridcat-mlp
version: 1
feature: shape
labels:
   - circular
   - rectangular
target: 9.0000000000000002e-01
scaler:
   mean: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.68241727e-01, 7.26850331e-01 ]
   scale: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.35445523e-02, 1.74097970e-01 ]
network:
   format: 3
   layer_sizes: [ 2, 2, 2 ]
   activation_function: SIGMOID_SYM
   f_param1: 1.
   f_param2: 1.
   min_val: -9.4999999999999996e-01
   max_val: 9.4999999999999996e-01
   min_val1: -9.7999999999999998e-01
   max_val1: 9.7999999999999998e-01
   training_params:
      train_method: RPROP
      dw0: 1.0000000000000001e-01
      dw_plus: 1.2000000000000000e+00
      dw_minus: 5.0000000000000000e-01
      dw_min: 1.1920928955078125e-07
      dw_max: 50.
      term_criteria:
         epsilon: 9.9999999999999995e-08
         iterations: 3000
   input_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   output_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   inv_output_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   weights:
      -
         - -1.1248128216065442e+01
         - 1.5034541807121723e+01
         - 1.4409480673389954e+00
         - -1.7363367624740367e+00
         - -5.2173960724284942e+00
         - 7.9327434349622434e+00
      -
         - 2.0230347718043098e+00
         - -1.4256271695741149e+00
         - -8.7405598312021482e-01
         - 1.4715925212065617e+00
         - -4.9611380560130425e-02
         - 4.6999468888092442e-02
