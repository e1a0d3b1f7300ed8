<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3.9.1's direct integrator adds a delta light once per emitter sample.
     A diffuse plane (reflectance 0.5) lit head-on by a directional light of irradiance
     pi: every pixel's radiance is exactly 0.5 * pi / pi = 0.5 whatever emitter_samples
     is. Mitsuba renders 0.5 * emitter_samples.
     mitsuba -D emitter_samples=4 direct-delta-emitter-samples.xml -->
<scene version="3.0.0">
    <default name="emitter_samples" value="1"/>
    <default name="spp" value="4"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="$emitter_samples"/>
        <integer name="bsdf_samples" value="1"/>
    </integrator>

    <sensor type="orthographic">
        <transform name="to_world">
            <lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="8"/>
            <integer name="height" value="8"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>

    <emitter type="directional">
        <vector name="direction" value="0, 0, -1"/>
        <rgb name="irradiance" value="3.14159265"/>
    </emitter>
</scene>
