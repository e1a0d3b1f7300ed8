<?xml version="1.0" encoding="utf-8"?>
<!-- A scattering medium behind a dielectric boundary (a glass sphere, eta 1.5, full of
     a bluish homogeneous medium): paths refract in and out, and emitter samples from
     inside are blocked by the glass, so sample_emitters (a parameter) changes the
     variance, not the image. A spot light and a constant environment light it. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="sample_emitters" value="true"/>

    <integrator type="volpath">
        <integer name="max_depth" value="24"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.6, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.6, 0.6, 0.6"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="1.5, 3, 1" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <rgb name="intensity" value="15, 15, 15"/>
        <float name="cutoff_angle" value="25"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="jelly">
        <point name="center" x="0" y="0.65" z="0"/>
        <float name="radius" value="0.65"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
        </bsdf>
        <medium type="homogeneous" name="interior">
            <rgb name="albedo" value="0.6, 0.8, 0.95"/>
            <float name="sigma_t" value="2.5"/>
            <boolean name="sample_emitters" value="$sample_emitters"/>
            <phase type="hg"><float name="g" value="0.3"/></phase>
        </medium>
    </shape>
</scene>
